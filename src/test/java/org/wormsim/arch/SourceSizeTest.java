package org.wormsim.arch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Keeps the sizes docs/ARCHITECTURE.md promises a reader: no main source file over
 * {@value #MAX_FILE_LINES} lines, and the command line no more than {@value #MAX_CLI_LINES} lines
 * in all (it parses, validates and delegates; the work is in the use-case packages).
 */
class SourceSizeTest {
    static final int MAX_FILE_LINES = 400;
    static final int MAX_CLI_LINES = 2000;
    private static final Path MAIN = Path.of("src", "main", "java", "org", "wormsim");

    private static List<Path> sources(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(p -> p.toString().endsWith(".java")).sorted().toList();
        }
    }

    private static long lines(Path file) throws IOException {
        try (Stream<String> s = Files.lines(file)) {
            return s.count();
        }
    }

    @Test
    void noMainSourceFileIsLongerThanFourHundredLines() throws IOException {
        List<String> long_ = new ArrayList<>();
        for (Path p : sources(MAIN)) {
            long n = lines(p);
            if (n > MAX_FILE_LINES) {
                long_.add(MAIN.relativize(p) + ": " + n + " lines");
            }
        }
        assertEquals(List.of(), long_);
    }

    @Test
    void theCommandLineStaysSmall() throws IOException {
        long total = 0;
        for (Path p : sources(MAIN.resolve("cli"))) {
            total += lines(p);
        }
        assertTrue(total <= MAX_CLI_LINES, "cli holds " + total + " lines, more than " + MAX_CLI_LINES);
    }
}
