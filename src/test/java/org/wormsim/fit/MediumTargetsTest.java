package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.InputException;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Medium;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;

/** Literature targets that name their medium: read per point, and compared with the worm in that medium. */
class MediumTargetsTest {
    @TempDir
    Path dir;

    private static Evaluator evaluator(List<Target> ts) {
        ParameterSpace space = new ParameterSpace(ModelConfigs.loader().defaultsTree(),
                List.of(FreeParameter.parse("cpg.intervalMs=80:200")));
        return new Evaluator(space, ts, new Objective(Objective.defaultWeights()), new Evaluator.RunLength(6, 2));
    }

    private Path write(String json) throws Exception {
        Path f = dir.resolve("lit.json");
        Files.writeString(f, json);
        return f;
    }

    @Test
    void theShippedCurveGivesOneTargetPerViscosityOfThePublishedTable() throws Exception {
        List<Target> ts = Targets.loadAll(Targets.Spec.of(Path.of("data/targets/fang-yen-2010.json"), null));
        List<String[]> rows = new ArrayList<>();
        for (String line : Files.readAllLines(Path.of("data/published/gait-vs-viscosity.csv"))) {
            String[] c = line.split(",");
            if (c[3].equals("fang-yen-2010") && c[0].equals("frequency_hz")) {
                rows.add(c);
            }
        }
        assertEquals(8, rows.size());
        assertEquals(rows.size(), ts.size());
        for (int i = 0; i < ts.size(); i++) {
            Target t = ts.get(i);
            assertEquals(Medium.FLUID, t.medium().medium());
            assertEquals(Double.parseDouble(rows.get(i)[1]), t.medium().viscosityMPaS(), 1e-9 * t.medium().viscosityMPaS());
            assertEquals(Double.parseDouble(rows.get(i)[2]), t.goals().get(Feature.FREQUENCY).values()[0]);
            assertTrue(t.goals().containsKey(Feature.WAVELENGTH), t.name());
            assertTrue(t.name().endsWith(" @ " + t.medium()), t.name());
        }
    }

    @Test
    void aTargetInAFluidIsComparedWithTheWormSwimmingInThatFluid() throws Exception {
        Path f = write("{\"points\": [{\"medium\": \"fluid:3000\", \"features\": {\"frequency_hz\": {\"mean\": 0.5, \"sd\": 0.05}}}]}");
        Target t = Targets.loadAll(Targets.Spec.of(f, null)).get(0);
        WormConfig cfg = ModelConfigs.loader().load(null, null, List.of("controller.kind=PROPRIOCEPTIVE"));
        Evaluator ev = evaluator(List.of(t));
        double measured = ev.measure(cfg).get(0).get(Feature.FREQUENCY)[0];

        Evaluator.RunLength len = ev.lengthFor(t);
        WormConfig swimming = cfg.withEnvironment(cfg.environment().inFluid(new org.wormsim.model.Fluid(3000)));
        double direct = MeasuredRun.run(swimming, new MeasuredRun.Plan(len.seconds(), len.warmupS(), 25, 0))
                .features().frequencyHz();
        double onAgar = MeasuredRun.run(cfg, new MeasuredRun.Plan(len.seconds(), len.warmupS(), 25, 0))
                .features().frequencyHz();
        assertEquals(direct, measured, 0, "the run of the target's own medium");
        assertNotEquals(onAgar, measured, "not the model's own agar");
    }

    @Test
    void aSlowGoalInItsOwnMediumGetsWholePeriodsOfWarmUpAndMeasurement() throws Exception {
        Path f = write("{\"points\": [{\"medium\": \"fluid:28050\", \"features\": {\"frequency_hz\": {\"mean\": 0.1, \"sd\": 0.01}}},"
                + " {\"medium\": \"water\", \"features\": {\"frequency_hz\": {\"mean\": 2, \"sd\": 0.1}}}]}");
        List<Target> ts = Targets.loadAll(Targets.Spec.of(f, null));
        Evaluator ev = evaluator(ts);
        assertEquals(new Evaluator.RunLength(40 + 60, 40), ev.lengthFor(ts.get(0)), "4 periods warm-up, 6 measured");
        assertEquals(ev.length(), ev.lengthFor(ts.get(1)), "a fast goal keeps the fit's run");
        Target own = Targets.load(Targets.Spec.of(write("{\"features\": {\"frequency_hz\": {\"mean\": 0.1, \"sd\": 0.01}}}"), null));
        assertNull(own.medium());
        assertEquals(ev.length(), ev.lengthFor(own), "no medium: the model's own, with the fit's run");
    }

    @Test
    void badMediaAreRefusedNamingTheFieldAndPoint() throws Exception {
        InputException bad = assertThrows(InputException.class, () -> Targets.loadAll(Targets.Spec.of(write(
                "{\"points\": [{\"medium\": \"water\", \"features\": {\"frequency_hz\": {\"mean\": 2, \"sd\": 0.1}}},"
                        + " {\"medium\": \"honey\", \"features\": {\"frequency_hz\": {\"mean\": 1, \"sd\": 0.1}}}]}"), null)));
        assertTrue(bad.getMessage().contains("points[1].medium: expected agar, water or fluid:ETA"), bad.getMessage());
        InputException missing = assertThrows(InputException.class, () -> Targets.loadAll(Targets.Spec.of(write(
                "{\"points\": [{\"features\": {\"frequency_hz\": {\"mean\": 2, \"sd\": 0.1}}}]}"), null)));
        assertTrue(missing.getMessage().contains("points[0].medium"), missing.getMessage());
        InputException slow = assertThrows(InputException.class, () -> evaluator(Targets.loadAll(Targets.Spec.of(write(
                "{\"medium\": \"fluid:100\", \"features\": {\"frequency_hz\": {\"mean\": 0.001, \"sd\": 0.001}}}"), null))));
        assertTrue(slow.getMessage().contains("lit @ fluid:100") && slow.getMessage().contains("more than 3600"),
                slow.getMessage());
    }
}
