package org.wormsim.cli;

import picocli.CommandLine;

/**
 * An image size given as {@code WxH} on the command line.
 *
 * @param width px ≥ 16
 * @param height px ≥ 16
 */
record ImageSize(int width, int height) {
    /** Parses {@code 1024x768}. */
    static final class Converter implements CommandLine.ITypeConverter<ImageSize> {
        @Override
        public ImageSize convert(String s) {
            String[] p = s.trim().toLowerCase(java.util.Locale.ROOT).split("x");
            try {
                if (p.length == 2) {
                    int w = Integer.parseInt(p[0]);
                    int h = Integer.parseInt(p[1]);
                    if (w >= 16 && h >= 16 && w <= 8192 && h <= 8192) {
                        return new ImageSize(w, h);
                    }
                }
            } catch (NumberFormatException e) {
                // reported below
            }
            throw new CommandLine.TypeConversionException("size must be WxH with 16..8192 px each, e.g. 1024x768, got '" + s + "'");
        }
    }
}
