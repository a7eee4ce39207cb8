package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;

/**
 * {@code fit --motion path}: the drag of the agar fitted to a real path, the path of a replay. The
 * target here is a worm the model simulated on the default film (axial drag 0.022 N·s/m²), so the
 * drag that made it is known; a fit started three times too high must find it again.
 */
class FitPathTargetTest {
    @TempDir
    Path dir;

    private List<String> fit(Path target, Path out, String... extra) {
        return fit(target, out, 40, extra);
    }

    private List<String> fit(Path target, Path out, int evaluations, String... extra) {
        List<String> a = new ArrayList<>(List.of("fit", "--target", target.toString(), "--motion", "path",
                "--no-default-free", "--free", "environment.film.axialDragNsPerM2=0.0022:0.22:log",
                "--set", "environment.film.axialDragNsPerM2=0.066", "--evaluations", String.valueOf(evaluations), "--seed", "3",
                "--out", out.toString()));
        a.addAll(List.of(extra));
        return a;
    }

    private Path simulated() {
        Path run = dir.resolve("sim");
        assertEquals(0, CliRun.of("simulate", "--seconds", "10", "--quiet", "--out", run.toString()).exit());
        return run.resolve("worm.skeleton.csv");
    }

    @Test
    void aPathTargetGivesBackTheDragThatMadeThePath() throws Exception {
        Path out = dir.resolve("fit");
        CliRun r = CliRun.of(fit(simulated(), out).toArray(String[]::new));
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("uses path"), r.out());
        WormConfig fitted = ModelConfigs.loader().load(out.resolve("fitted.json"), List.of());
        double axial = fitted.environment().film().axialDragNsPerM2();
        System.out.printf("path target: axial drag fitted %.5f N·s/m² (made with 0.022)%n", axial);
        assertEquals(0.022, axial, 0.1 * 0.022);
        assertTrue(Files.readString(out.resolve("evaluations.csv")).lines().findFirst().orElseThrow()
                .contains("z2:worm:path"));
    }

    @Test
    void aPathFitIsTheSameOnOneAndTwoThreads() throws Exception {
        Path target = simulated();
        Path one = dir.resolve("one");
        Path two = dir.resolve("two");
        assertEquals(0, CliRun.of(fit(target, one, 12, "--threads", "1").toArray(String[]::new)).exit());
        assertEquals(0, CliRun.of(fit(target, two, 12, "--threads", "2").toArray(String[]::new)).exit());
        assertArrayEquals(Files.readAllBytes(one.resolve("evaluations.csv")), Files.readAllBytes(two.resolve("evaluations.csv")));
    }

    @Test
    void aPathTargetMustBeASkeletonOrWcon() throws Exception {
        Path lit = dir.resolve("lit.json");
        Files.writeString(lit, "{\"features\": {\"frequency_hz\": {\"mean\": 0.36, \"sd\": 0.08}}}");
        CliRun r = CliRun.of(fit(lit, dir.resolve("out")).toArray(String[]::new));
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains("--motion apply to skeleton and WCON targets"), r.err());
    }
}
