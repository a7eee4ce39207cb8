package org.wormsim.base;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * The lines of a UTF-8 text file, one at a time, decoded strictly: bytes that are not UTF-8 give an
 * {@link InputException} naming the file, the line and the byte ({@code FILE: not a text file
 * (invalid UTF-8 on line 3, byte 117)}) rather than a decoder's message. Lines end at {@code \n}
 * (a {@code \r} before it is dropped); a byte-order mark at the start is skipped, and so is an
 * incomplete character at the very end of an unterminated last line (a torn write). Tracks the line
 * number and where each line starts, and whether the last line had its {@code \n}.
 */
public final class TextLines implements AutoCloseable {
    private final Path file;
    private final InputStream in;
    private final CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder()
            .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
    private final byte[] buf = new byte[1 << 16];
    private int pos;
    private int len;
    private long bufStart;
    private byte[] line = new byte[256];
    private int lineNo;
    private long lineStart;
    private boolean terminated = true;

    private TextLines(Path file, InputStream in) {
        this.file = file;
        this.in = in;
    }

    /** Opens {@code file}; a missing one is an {@link InputException} ({@code FILE: no such file}). */
    public static TextLines open(Path file) throws IOException {
        try {
            return new TextLines(file, Files.newInputStream(file));
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        }
    }

    /** The next line without its ending, or null at the end of the file. */
    public String next() throws IOException {
        int n = 0;
        long start = bufStart + pos;
        boolean any = false;
        while (true) {
            if (pos == len && !fill()) {
                if (!any) {
                    return null;
                }
                terminated = false;
                break;
            }
            any = true;
            byte b = buf[pos++];
            if (b == '\n') {
                terminated = true;
                break;
            }
            if (n == line.length) {
                line = Arrays.copyOf(line, 2 * n);
            }
            line[n++] = b;
        }
        lineNo++;
        lineStart = start;
        int from = lineNo == 1 && n >= 3 && (line[0] & 0xff) == 0xef && (line[1] & 0xff) == 0xbb && (line[2] & 0xff) == 0xbf
                ? 3 : 0;
        if (n > from && line[n - 1] == '\r') {
            n--;
        }
        return decode(from, n);
    }

    private String decode(int from, int to) {
        ByteBuffer bytes = ByteBuffer.wrap(line, from, to - from);
        CharBuffer chars = CharBuffer.allocate(to - from);
        decoder.reset();
        CoderResult r = decoder.decode(bytes, chars, terminated);
        if (r.isError()) {
            throw new InputException(file + ": not a text file (invalid UTF-8 on line " + lineNo + ", byte "
                    + (lineStart + bytes.position()) + ")");
        }
        return chars.flip().toString();
    }

    private boolean fill() throws IOException {
        bufStart += len;
        pos = 0;
        len = Math.max(0, in.read(buf));
        return len > 0;
    }

    /** The file read. */
    public Path file() {
        return file;
    }

    /** Number of the last line returned (1-based; 0 before the first). */
    public int lineNo() {
        return lineNo;
    }

    /** Byte offset in the file where the last line returned starts. */
    public long lineStart() {
        return lineStart;
    }

    /** Whether the last line returned ended with {@code \n} (false for a file's unterminated last line). */
    public boolean terminated() {
        return terminated;
    }

    /**
     * {@code s} as it may appear inside a one-line message: control and line-separator characters
     * as {@code ?}, and cut to 200 characters.
     */
    public static String printable(String s) {
        StringBuilder b = new StringBuilder(Math.min(s.length(), 201));
        for (int i = 0; i < s.length() && b.length() < 200; i++) {
            char c = s.charAt(i);
            b.append(Character.isISOControl(c) || c == '\u2028' || c == '\u2029' ? '?' : c);
        }
        return b.length() < s.length() ? b.append('…').toString() : b.toString();
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}
