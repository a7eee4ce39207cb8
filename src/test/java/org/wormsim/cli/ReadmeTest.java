package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The README quotes what its first command prints; a fresh run of that command must print exactly
 * that (the output is deterministic), so the README cannot drift from the program.
 */
class ReadmeTest {
    @TempDir
    Path dir;

    /** The lines of the first fenced block after {@code marker} in README.md. */
    private static List<String> quotedBlockAfter(String marker) throws Exception {
        String readme = Files.readString(Path.of("README.md"));
        int at = readme.indexOf(marker);
        assertTrue(at >= 0, "README has no '" + marker + "'");
        int open = readme.indexOf("```\n", at) + 4;
        int close = readme.indexOf("```", open);
        return readme.substring(open, close).lines().toList();
    }

    @Test
    void theQuotedSummaryIsWhatTheFirstCommandPrints() throws Exception {
        List<String> quoted = quotedBlockAfter("printing a summary like");
        Path out = dir.resolve("demo");
        CliRun r = CliRun.of("simulate", "--out", out.toString(), "--force");
        assertEquals(0, r.exit(), r.err());
        List<String> printed = r.out().replace(out.toString(), "out/demo").lines().toList();
        assertEquals(quoted, printed);
    }
}
