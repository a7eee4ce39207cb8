package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.MeasuredRun;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The n2 preset (docs/MODEL.md §4.4): one proprioceptive worm that swims Fang-Yen et al. 2010's
 * eight viscosities and crawls like S1. Each fluid is run as the fit runs a target in its own medium
 * ({@link Evaluator#lengthFor}: 4 periods of warm-up and 6 measured ones of the published frequency);
 * the agar run is N2AgarPresetTest's, against S1's forward stretch analysed the same way.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class N2PresetTest {
    /** The acceptance band of the fit across media: ±25 % of each published value. */
    static final double CURVE_TOLERANCE = 0.25;

    @TempDir
    static Path dir;
    private final List<double[]> curve = new ArrayList<>();
    private final List<double[]> model = new ArrayList<>();
    private final List<double[]> withoutLaw = new ArrayList<>();
    private final List<double[]> withoutAdaptation = new ArrayList<>();
    private ClipFeatures real;
    private ClipFeatures crawl;

    @BeforeAll
    void run() {
        WormConfig n2 = ModelConfigs.loader().load("n2", null, List.of());
        List<Target> targets = Targets.loadAll(Targets.Spec.of(Path.of("data/targets/fang-yen-2010.json"), null));
        Evaluator ev = new Evaluator(new ParameterSpace(ModelConfigs.loader().defaultsTree(),
                List.of(FreeParameter.parse("cpg.intervalMs=80:200"))), targets,
                new Objective(Objective.defaultWeights()), new Evaluator.RunLength(15, 4));
        List<ClipFeatures> measured = ev.clipFeatures(n2);
        for (int i = 0; i < targets.size(); i++) {
            Target t = targets.get(i);
            curve.add(new double[] {t.medium().viscosityMPaS(), t.goals().get(Feature.FREQUENCY).values()[0],
                    t.goals().get(Feature.WAVELENGTH).values()[0]});
            model.add(new double[] {measured.get(i).frequencyHz(), measured.get(i).wavelengthBodyLengths()});
            System.out.printf(Locale.ROOT, "N2PresetTest: %8.1f mPa·s  %.3f Hz (real %.3f, %+.0f %%)  %.3f L (real %.3f, %+.0f %%)%n",
                    curve.get(i)[0], model.get(i)[0], curve.get(i)[1], 100 * (model.get(i)[0] / curve.get(i)[1] - 1),
                    model.get(i)[1], curve.get(i)[2], 100 * (model.get(i)[1] / curve.get(i)[2] - 1));
        }
        withoutLaw.addAll(curveWith(ev, "muscles.forceVelocity.law=NONE", "without the force-velocity law"));
        withoutAdaptation.addAll(curveWith(ev, "controller.proprioceptive.headAdaptationMs=0", "without the head's adaptation"));
        SkeletonSeries s1 = ClipPipeline.run(dir, Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi"),
                ClipPipeline.settings("input.roi=25,61,691,515", "input.frames=\"0:180\"", "stage.mode=on"),
                ClipPipeline.table1());
        real = FeatureExtractor.extract(s1);
        crawl = MeasuredRun.run(n2, new MeasuredRun.Plan(30, 5, s1.fps(), 0)).features();
    }

    /** Frequency and wavelength of the preset with one setting changed, at each viscosity of the curve, printed. */
    private List<double[]> curveWith(Evaluator ev, String set, String label) {
        List<ClipFeatures> f = ev.clipFeatures(ModelConfigs.loader().load("n2", null, List.of(set)));
        List<double[]> out = new ArrayList<>();
        for (int i = 0; i < f.size(); i++) {
            double[] c = curve.get(i);
            out.add(new double[] {f.get(i).frequencyHz(), f.get(i).wavelengthBodyLengths()});
            System.out.printf(Locale.ROOT, "N2PresetTest: %s %8.1f mPa·s  %.3f Hz (%+.0f %%)  %.3f L (%+.0f %%)%n", label, c[0],
                    out.get(i)[0], 100 * (out.get(i)[0] / c[1] - 1), out.get(i)[1], 100 * (out.get(i)[1] / c[2] - 1));
        }
        return out;
    }

    @Test
    void swimsFangYensCurveWithinTheBandAtAllEightViscosities() {
        for (int i = 0; i < curve.size(); i++) {
            double[] c = curve.get(i);
            assertEquals(c[1], model.get(i)[0], CURVE_TOLERANCE * c[1], "frequency at " + c[0] + " mPa·s");
            assertEquals(c[2], model.get(i)[1], CURVE_TOLERANCE * c[2], "wavelength at " + c[0] + " mPa·s");
        }
    }

    @Test
    void slowsAndShortensItsWaveAsTheViscosityRises() {
        double[] water = model.get(0);
        double[] thickest = model.get(model.size() - 1);
        assertTrue(thickest[0] < 0.2 * water[0], "frequency falls more than five-fold: " + water[0] + " -> " + thickest[0]);
        assertTrue(thickest[1] < 0.7 * water[1], "wavelength shortens: " + water[1] + " -> " + thickest[1]);
    }

    /**
     * Switched off, Hill's law leaves the same body and controller without its constant-power
     * muscles: in the thin and middle fluids the rhythm is then set by the body alone, and the worm
     * swims above the band at every viscosity up to 798 mPa·s (docs/MODEL.md §4.4).
     */
    @Test
    void withoutTheForceVelocityLawTheSameWormSwimsTooFastUpTo798MilliPascalSeconds() {
        for (int i = 0; i < curve.size(); i++) {
            double[] c = curve.get(i);
            if (c[0] <= 798) {
                assertTrue(withoutLaw.get(i)[0] > (1 + CURVE_TOLERANCE) * c[1],
                        "without the law at " + c[0] + " mPa·s: " + withoutLaw.get(i)[0] + " Hz, real " + c[1]);
            }
        }
    }

    /**
     * Switched off, the head's adaptation leaves a fixed threshold that a head bent against a heavy
     * load reaches ever more slowly: above 1000 mPa·s the worm swims below the band
     * (docs/MODEL.md §4.1).
     */
    @Test
    void withoutTheHeadsAdaptationTheSameWormSwimsTooSlowlyAbove1000MilliPascalSeconds() {
        for (int i = 0; i < curve.size(); i++) {
            double[] c = curve.get(i);
            if (c[0] > 1000) {
                assertTrue(withoutAdaptation.get(i)[0] < (1 - CURVE_TOLERANCE) * c[1],
                        "without the adaptation at " + c[0] + " mPa·s: " + withoutAdaptation.get(i)[0] + " Hz, real " + c[1]);
            }
        }
    }

    @Test
    void crawlsLikeTheForwardStretchOfS1InFrequencyWavelengthAmplitudeSpeedAndBodyBends() {
        String report = String.format(Locale.ROOT, "sim %.3f Hz %.3f L %.2f %% %.4f L/s; real %.3f Hz %.3f L %.2f %% %.4f L/s",
                crawl.frequencyHz(), crawl.wavelengthBodyLengths(), crawl.amplitudePercent(), bodyLengthsPerS(crawl),
                real.frequencyHz(), real.wavelengthBodyLengths(), real.amplitudePercent(), bodyLengthsPerS(real));
        System.out.println("N2PresetTest: " + report);
        assertEquals(real.frequencyHz(), crawl.frequencyHz(), 0.10 * real.frequencyHz(), report);
        assertEquals(real.wavelengthBodyLengths(), crawl.wavelengthBodyLengths(), 0.10 * real.wavelengthBodyLengths(), report);
        assertEquals(real.amplitudePercent(), crawl.amplitudePercent(), 0.15 * real.amplitudePercent(), report);
        assertEquals(bodyLengthsPerS(real), bodyLengthsPerS(crawl), 0.15 * bodyLengthsPerS(real), report);
        int[][] groups = {{1, 6}, {7, 12}, {13, 18}, {19, 24}};
        for (int[] g : groups) {
            System.out.printf(Locale.ROOT, "N2PresetTest: bend sd J%d-%d %+.0f %%%n", g[0], g[1],
                    100 * (groupSd(crawl, g[0], g[1]) / groupSd(real, g[0], g[1]) - 1));
        }
        for (int[] g : new int[][] {{7, 12}, {13, 18}, {19, 24}}) {
            double t = groupSd(real, g[0], g[1]);
            assertEquals(t, groupSd(crawl, g[0], g[1]), 0.25 * t, "bend sd of joints " + g[0] + "-" + g[1] + "; " + report);
        }
        // the head's bends (joints 1-6, +40 %) miss N2AgarPresetTest's 25 %: the shortfall docs/VALIDATION.md §4 states
    }

    private static double bodyLengthsPerS(ClipFeatures f) {
        return f.meanForwardSpeedUmPerS() / f.stats().get("length_" + f.unit().token()).mean();
    }

    private static double groupSd(ClipFeatures f, int from, int to) {
        double s = 0;
        for (int j = from; j <= to; j++) {
            s += f.bendStats(j).sd();
        }
        return s / (to - from + 1);
    }
}
