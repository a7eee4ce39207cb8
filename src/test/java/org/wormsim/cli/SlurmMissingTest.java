package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code --slurm} on a machine without SLURM: the jar run with a PATH that holds no sbatch. */
class SlurmMissingTest {
    @Test
    void withoutSlurmTheOptionIsOneLineSayingWhatIsMissingAndExitTwo(@TempDir Path dir) throws Exception {
        Path spec = dir.resolve("s.json");
        Files.writeString(spec, "{\"seconds\": 1, \"parameters\": {\"cpg.intervalMs\": [120]}}");
        Path emptyBin = Files.createDirectory(dir.resolve("bin"));
        Path out = dir.resolve("out");
        ProcessBuilder pb = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), Main.class.getName(), "sweep", spec.toString(), "--out",
                out.toString(), "--slurm");
        pb.environment().put("PATH", emptyBin.toString());
        pb.redirectOutput(dir.resolve("stdout").toFile()).redirectError(dir.resolve("stderr").toFile());
        int exit = pb.start().waitFor();
        List<String> err = Files.readAllLines(dir.resolve("stderr")).stream().filter(l -> !l.isBlank()).toList();
        assertEquals(2, exit, String.join("\n", err));
        assertEquals(1, err.size(), err.toString());
        assertTrue(err.get(0).contains("--slurm") && err.get(0).contains("sbatch") && err.get(0).contains("not installed"),
                err.get(0));
        assertFalse(Files.exists(out), "nothing written");
    }
}
