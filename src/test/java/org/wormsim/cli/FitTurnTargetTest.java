package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;

/**
 * {@code fit --motion turn}: the model's own turn fitted to a clip's turn event. The target here is
 * the n2-agar worm's own escape sequence (a reversal at 6 s, its turn at 10 s, 2.5 s long, its
 * forward wave at the turn's start), so the
 * turn's duration that made it is known; a fit started at the preset's 4.1 s must find it again,
 * within 10 % (the target's schedule is read off its motion states, which place the reversal a
 * quarter of a second late, and show its reversal as two backward stretches, which the target
 * reads as one).
 */
class FitTurnTargetTest {
    @TempDir
    Path dir;

    private Path simulated(String... set) {
        Path run = dir.resolve("sim");
        List<String> a = new java.util.ArrayList<>(List.of("simulate", "--preset", "n2-agar", "--seconds", "16", "--quiet",
                "--out", run.toString()));
        for (String s : set) {
            a.addAll(List.of("--set", s));
        }
        assertEquals(0, CliRun.of(a.toArray(String[]::new)).exit());
        return run.resolve("worm.skeleton.csv");
    }

    private static String[] fit(Path target, Path out) {
        return new String[] {"fit", "--target", target.toString(), "--motion", "turn", "--preset", "n2-agar",
            "--set", "cpg.turn.forwardAfterS=0", "--no-default-free", "--free", "cpg.turn.durationS=1:6:log",
            "--evaluations", "30", "--seed", "3",
            "--out", out.toString()};
    }

    @Test
    void aTurnTargetGivesBackTheTurnDurationThatMadeIt() throws Exception {
        Path target = simulated("cpg.reversals=[6]", "cpg.omegaTurns=[10]", "cpg.turn.durationS=2.5", "cpg.turn.forwardAfterS=0");
        Path out = dir.resolve("fit");
        CliRun r = CliRun.of(fit(target, out));
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("uses turn_lag, turn_duration, turn_depth"), r.out());
        WormConfig fitted = ModelConfigs.loader().load(out.resolve("fitted.json"), List.of());
        double d = fitted.cpg().turn().durationS();
        System.out.printf("turn target: turn duration fitted %.3f s (made with 2.5)%n", d);
        assertEquals(2.5, d, 0.1 * 2.5);
        assertTrue(Files.readString(out.resolve("evaluations.csv")).lines().findFirst().orElseThrow()
                .contains("z2:worm:turn_lag"));
        // a fit from a fitted preset keeps the preset's provenance
        assertEquals(ModelConfigs.loader().presetTree("n2-agar").get("@fit"),
                Json.mapper().readTree(out.resolve("fitted.json").toFile()).get("@fit").get("base"));
    }

    @Test
    void aTurnWithoutAReversalBeforeItIsFittedWithoutItsLag() throws Exception {
        Path target = simulated("cpg.omegaTurns=[10]");
        Path out = dir.resolve("fit");
        String[] a = fit(target, out);
        a[java.util.Arrays.asList(a).indexOf("30")] = "4";
        CliRun r = CliRun.of(a);
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("the model run with no reversal and its turn's forward wave at"), r.out());
        assertTrue(r.out().contains("not turn_lag (no backward stretch before the turn)"), r.out());
    }

    @Test
    void aClipWithoutATurnIsRefusedInOneLine() {
        Path target = simulated();
        CliRun r = CliRun.of(fit(target, dir.resolve("fit")));
        assertEquals(2, r.exit(), r.err());
        assertEquals(1, r.errLines(), r.err());
        assertTrue(r.err().contains("has no turn event in all frames (--motion turn)"), r.err());
    }

    @Test
    void aTurnTargetMustBeASkeletonOrWcon() throws Exception {
        Path lit = dir.resolve("lit.json");
        Files.writeString(lit, "{\"features\": {\"frequency_hz\": {\"mean\": 0.36, \"sd\": 0.08}}}");
        CliRun r = CliRun.of(fit(lit, dir.resolve("out")));
        assertEquals(2, r.exit(), r.err());
        assertTrue(r.err().contains("--motion apply to skeleton and WCON targets"), r.err());
    }
}
