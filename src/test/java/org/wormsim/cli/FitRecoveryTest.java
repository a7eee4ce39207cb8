package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;
import org.wormsim.fit.FreeParameter;
import org.wormsim.fit.ParameterSpace;
import org.wormsim.fit.WeightProfile;
import org.wormsim.io.ModelConfigs;

/**
 * A fit finds what a gait determines: a simulated worm made with Δt 120 ms, a lateral film drag of
 * 0.5 N·s/m² (2.3× the default) and a different weight profile is the target, and a fit from the
 * defaults reproduces its features (5 %) and recovers its interval Δt (5 %). The film's drag is
 * not determined by these features at that precision (docs/FIT.md, "What a fit can determine"):
 * softer cuticle, other weights and another drag anisotropy reproduce the same four features
 * within 0.5 %, so the test does not ask for it. The default free set holds muscle strength (only
 * force ratios are determined by a gait, ForceScaleDegeneracyTest); the CPG wavelength λ is held at
 * the target's (the paper's 22) because with it free a λ of 21 with other damping and weights
 * reproduces this target's features within 0.5 %, so the interval
 * Δt = period/λ is then not determined.
 */
class FitRecoveryTest {
    @TempDir
    Path dir;

    /** The weights the knots 0.7, 1, 0.8, 0.6, 0.3 give, so the target lies in the fit's family. */
    private static String weights() {
        double[] knots = {0.7, 1, 0.8, 0.6, 0.3};
        List<FreeParameter> p = new java.util.ArrayList<>();
        for (int j : WeightProfile.KNOT_JOINTS) {
            p.add(new FreeParameter(WeightProfile.key(j), 0, 1, false, false));
        }
        JsonNode w = new ParameterSpace(ModelConfigs.loader().defaultsTree(), p).tree(knots).get("cpg").get("weights");
        return "cpg.weights=" + w;
    }

    @Test
    void recoversTheFeaturesAndTheIntervalOfAKnownWorm() throws Exception {
        Path target = dir.resolve("target");
        assertEquals(0, CliRun.of("simulate", "--seconds", "15", "--out", target.toString(), "--quiet",
                "--set", "cpg.intervalMs=120", "--set", "environment.film.lateralDragNsPerM2=0.5", "--set", weights()).exit());
        Path out = dir.resolve("fit");
        CliRun r = CliRun.of("fit", "--target", target.resolve("worm.skeleton.csv").toString(), "--frames", "100:375",
                "--out", out.toString(), "--fix", "cpg.wavelengthJoints", "--evaluations", "1200", "--seed", "1");
        assertEquals(0, r.exit(), r.err());
        JsonNode res = Json.mapper().readTree(Files.readString(out.resolve("fit.json"))).get("result");
        var fitted = ModelConfigs.loader().load(out.resolve("fitted.json"), List.of());
        double dt = fitted.cpg().intervalMs();
        assertEquals(120, dt, 0.05 * 120, r.out());
        for (JsonNode f : res.get("features")) {
            double v = f.get("value").asDouble();
            assertEquals(v, f.get("fitted").asDouble(), 0.05 * Math.abs(v), f.get("feature").asText() + "\n" + r.out());
        }
    }
}
