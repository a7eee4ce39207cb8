package org.wormsim.io;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.wormsim.base.InputException;

/**
 * Reader of the project's text tables (body and skeleton files): a magic first line, then
 * {@code # key: value} header lines, then a column line, then one row per line. Keeps the line
 * number so every error can name it.
 */
final class HeaderedText implements AutoCloseable {
    private final Path file;
    private final BufferedReader reader;
    private final Map<String, String> meta = new LinkedHashMap<>();
    private final String columns;
    private int lineNo;

    private HeaderedText(Path file, String magic, String kind) throws IOException {
        this.file = file;
        this.reader = Files.newBufferedReader(file, StandardCharsets.UTF_8);
        try {
            if (!magic.equals(reader.readLine())) {
                throw new InputException(file + ": not a wormsim " + kind + " file (first line must be '" + magic + "')");
            }
            lineNo = 1;
            String line;
            while ((line = reader.readLine()) != null && line.startsWith("#")) {
                lineNo++;
                int c = line.indexOf(':');
                if (c < 0) {
                    throw new InputException(file + ": line " + lineNo + ": header line without 'key: value'");
                }
                meta.put(line.substring(1, c).trim(), line.substring(c + 1).trim());
            }
            lineNo++;
            columns = line;
        } catch (IOException | RuntimeException e) {
            reader.close();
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
     * read error, and a malformed value (an {@link IllegalArgumentException} from {@code rows},
     * whose message says what and, where it knows, the line).
     */
    static <T> T read(Path file, String magic, String kind, Rows<T> rows) {
        try (HeaderedText t = new HeaderedText(file, magic, kind)) {
            return rows.read(t);
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (IOException e) {
            throw new InputException(file + ": cannot read: " + e.getMessage());
        } catch (IllegalArgumentException e) {
            throw new InputException(file + ": " + e.getMessage());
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
        return lineNo;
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
        String line = reader.readLine();
        if (line != null) {
            lineNo++;
        }
        return line;
    }

    @Override
    public void close() throws IOException {
        reader.close();
    }
}
