package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.io.ModelConfigs;

/** An interrupted fit (Ctrl-C: the shutdown hook calls interrupt) stops after its generation with a valid best. */
class FitRunTest {
    @TempDir
    Path dir;

    @Test
    void anInterruptedFitStopsAfterTheGenerationUnderWayAndLeavesALoadableBest() throws Exception {
        Path lit = dir.resolve("lit.json");
        Files.writeString(lit, "{\"features\": {\"frequency_hz\": {\"mean\": 0.4, \"sd\": 0.02}}}");
        List<Target> ts = List.of(Targets.load(Targets.Spec.of(lit, null)));
        ParameterSpace space = new ParameterSpace(ModelConfigs.loader().defaultsTree(),
                List.of(FreeParameter.parse("cpg.intervalMs=80:200")));
        Evaluator ev = new Evaluator(space, ts, new Objective(Objective.defaultWeights()), new Evaluator.RunLength(6, 2));
        FitRun run = new FitRun(ev, new FitRun.Settings(400, 0, 1, 2, 0.25), dir, FitRun.provenance());
        int[] batches = {0};
        FitRun.Result r = run.run(false, (done, budget, evals, best) -> {
            if (++batches[0] == 2) {
                run.interrupt();
            }
        });
        assertTrue(r.stopped() && run.interrupted());
        assertEquals(2, batches[0], "no generation after the interruption");
        assertEquals(r.evaluations() + 1, Files.readAllLines(dir.resolve(FitRun.EVALUATIONS)).size(), "every evaluation logged");
        var best = ModelConfigs.loader().load(dir.resolve(FitRun.FITTED), List.of());
        assertEquals(r.best().values().get("cpg.intervalMs"), best.cpg().intervalMs());
    }
}
