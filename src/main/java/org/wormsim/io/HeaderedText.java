package org.wormsim.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.wormsim.base.InputException;
import org.wormsim.base.TextLines;

/**
 * Reader of the project's text tables (centre-line and skeleton files): a magic first line, then
 * {@code # key: value} header lines (each key once), then a column line, then one row per line,
 * all strict UTF-8 ({@link TextLines}). Keeps the line number so every error can name it.
 */
final class HeaderedText implements AutoCloseable {
    private final Path file;
    private final TextLines lines;
    private final Map<String, String> meta = new LinkedHashMap<>();
    private final String columns;
    private int[] frames = new int[64];
    private int frameCount;

    private HeaderedText(Path file, String magic, String kind) throws IOException {
        this.file = file;
        this.lines = TextLines.open(file);
        try {
            String first = lines.next();
            if (!magic.equals(first)) {
                throw new InputException(file + ": not a wormsim " + kind + " file (" + (first == null ? "it is empty"
                        : "line 1 is not '" + magic + "'") + ")");
            }
            String line;
            while ((line = lines.next()) != null && line.startsWith("#")) {
                int c = line.indexOf(':');
                if (c < 0) {
                    throw new InputException(at() + "header line without 'key: value'");
                }
                String key = line.substring(1, c).trim();
                if (meta.put(key, line.substring(c + 1).trim()) != null) {
                    throw new InputException(at() + "header key '" + TextLines.printable(key) + "' appears twice");
                }
            }
            columns = line;
        } catch (IOException | RuntimeException e) {
            lines.close();
            throw e;
        }
    }

    /** What a reader makes of a file's header and rows. */
    @FunctionalInterface
    interface Rows<T> {
        T read(HeaderedText text) throws IOException;
    }

    /**
     * Opens {@code file}, reads its header (the first line must be {@code magic}) and hands it to
     * {@code rows}. Every failure is an {@link InputException} naming the file: a missing file, a
     * read error, bytes that are not UTF-8, and a malformed value (an {@link IllegalArgumentException}
     * from {@code rows}, whose message says what and, where it knows, the line).
     */
    static <T> T read(Path file, String magic, String kind, Rows<T> rows) {
        try (HeaderedText t = new HeaderedText(file, magic, kind)) {
            return rows.read(t);
        } catch (IOException e) {
            throw new InputException(file + ": cannot read: " + TextLines.printable(String.valueOf(e.getMessage())));
        } catch (IllegalArgumentException e) {
            throw new InputException(file + ": " + TextLines.printable(String.valueOf(e.getMessage())));
        }
    }

    /** The header's key/value pairs, in file order (mutable copy for the caller to pick from). */
    Map<String, String> meta() {
        return new LinkedHashMap<>(meta);
    }

    /** The column line (null when the file ends after the header). */
    String columns() {
        return columns;
    }

    /** Line number of the last line read. */
    int lineNo() {
        return lines.lineNo();
    }

    /** {@code "FILE: line N: "}, the start of a message about the last line read. */
    String at() {
        return file + ": line " + lines.lineNo() + ": ";
    }

    /**
     * Checks that the row just read, of frame {@code index}, comes after every earlier row's frame:
     * frames are in strictly increasing order, so a repeated one is refused as appearing twice.
     */
    void checkFrameOrder(int index) {
        if (frameCount > 0 && index <= frames[frameCount - 1]) {
            boolean seen = java.util.Arrays.binarySearch(frames, 0, frameCount, index) >= 0;
            throw new InputException(at() + "frame " + index + (seen ? " appears twice"
                    : " comes after frame " + frames[frameCount - 1] + " (frames are in increasing order)"));
        }
        if (frameCount == frames.length) {
            frames = java.util.Arrays.copyOf(frames, 2 * frameCount);
        }
        frames[frameCount++] = index;
    }

    /** A header value that must be present. */
    String require(String key) {
        String v = meta.get(key);
        if (v == null) {
            throw new InputException(file + ": header lacks '# " + key + ": …'");
        }
        return v;
    }

    /** The next row, or null at the end. */
    String nextLine() throws IOException {
        return lines.next();
    }

    @Override
    public void close() throws IOException {
        lines.close();
    }
}
