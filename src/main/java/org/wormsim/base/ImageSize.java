package org.wormsim.base;

import java.util.Locale;

/**
 * The size of an image or a window, written {@code WxH} ({@code 1024x768}).
 *
 * @param width px, 16 … 8192
 * @param height px, 16 … 8192
 */
public record ImageSize(int width, int height) {
    public ImageSize {
        if (width < 16 || height < 16 || width > 8192 || height > 8192) {
            throw new IllegalArgumentException("size must be WxH with 16..8192 px each, e.g. 1024x768, got "
                    + width + "x" + height);
        }
    }

    /**
     * Parses {@code WxH}.
     *
     * @throws IllegalArgumentException saying what is expected
     */
    public static ImageSize parse(String text) {
        String[] p = text.trim().toLowerCase(Locale.ROOT).split("x");
        try {
            if (p.length == 2) {
                return new ImageSize(Integer.parseInt(p[0]), Integer.parseInt(p[1]));
            }
        } catch (IllegalArgumentException e) {
            // reported below, with the text as given
        }
        throw new IllegalArgumentException("size must be WxH with 16..8192 px each, e.g. 1024x768, got '" + text + "'");
    }

    @Override
    public String toString() {
        return width + "x" + height;
    }
}
