package org.wormsim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;

/**
 * Gait adaptation from water to stiffer media (docs/MODEL.md §4.1), measured as a filmed worm is
 * (MeasuredRun: planar engine, 25 fps, the feature extractor) over 10 s after a 3 s start. The
 * proprioceptive worm's frequency and wavelength fall as the medium's viscosity grows, as real
 * worms' do (Fang-Yen et al. 2010: ≈ 1.7–2 Hz and ≈ 1.5 body lengths in buffer); the clock-driven
 * CPG keeps its frequency 1/(λΔt) in every medium, so the adaptation comes from the feedback.
 */
class GaitAdaptationTest {
    /** Viscosities, mPa·s: water, then glycerol–water-like fluids a decade or half a decade apart. */
    private static final double[] VISCOSITIES_MPAS = {1, 10, 30, 100, 300};
    /** The extractor's frequency resolution on such runs (docs: "within the extractor's 1 %"). */
    private static final double EXTRACTOR_TOLERANCE = 0.01;
    private static final MeasuredRun.Plan PLAN = new MeasuredRun.Plan(13, 3, 25, 0);

    private static ClipFeatures measure(WormConfig c) {
        MeasuredRun.Result r = MeasuredRun.run(c, PLAN);
        assertTrue(r.complete(), () -> String.valueOf(r.recording().failure()));
        return r.features();
    }

    /**
     * Water and five viscosities between it and the swim-crawl preset's film (whose lateral drag
     * equals that of a 772 mPa·s fluid).
     */
    private static final double[] SWIM_CRAWL_VISCOSITIES_MPAS = {1, 3, 10, 30, 100, 300};

    private static List<ClipFeatures> series(String controller) {
        return series(null, controller, VISCOSITIES_MPAS);
    }

    private static List<ClipFeatures> series(String preset, String controller, double[] viscosities) {
        List<ClipFeatures> out = new ArrayList<>();
        for (double eta : viscosities) {
            out.add(measure(ModelConfigs.loader().load(preset, null, List.of("environment.medium=FLUID",
                    "environment.fluid.viscosityMPaS=" + eta, "controller.kind=" + controller))));
        }
        return out;
    }

    private static void assertSwimsFastAndAdapts(List<ClipFeatures> s, double[] viscosities) {
        String all = table(s, viscosities);
        assertTrue(s.get(0).frequencyHz() >= 1.2, "water frequency: " + all);
        assertTrue(s.get(0).wavelengthBodyLengths() >= 1.2, "water wavelength: " + all);
        for (int i = 1; i < s.size(); i++) {
            assertTrue(s.get(i).frequencyHz() < s.get(i - 1).frequencyHz() * (1 - EXTRACTOR_TOLERANCE),
                    "frequency must fall at " + viscosities[i] + " mPa·s:" + all);
            assertTrue(s.get(i).wavelengthBodyLengths() < s.get(i - 1).wavelengthBodyLengths(),
                    "wavelength must fall at " + viscosities[i] + " mPa·s:" + all);
            assertTrue(s.get(i).waveDirection() > 0, "wave runs head to tail:" + all);
        }
    }

    private static String table(List<ClipFeatures> s) {
        return table(s, VISCOSITIES_MPAS);
    }

    private static String table(List<ClipFeatures> s, double[] viscosities) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < s.size(); i++) {
            String medium = i < viscosities.length ? String.format("%.0f mPa·s", viscosities[i]) : "agar";
            b.append(String.format(" %s: %.3f Hz, %.3f L;", medium, s.get(i).frequencyHz(),
                    s.get(i).wavelengthBodyLengths()));
        }
        return b.toString();
    }

    @Test
    void proprioceptiveWormSwimsFastWithALongWaveInWaterAndBothFallWithViscosity() {
        assertSwimsFastAndAdapts(series("PROPRIOCEPTIVE"), VISCOSITIES_MPAS);
    }

    /**
     * The swim-crawl preset (docs/MODEL.md §4.2): one body and one proprioceptive controller that
     * swims in water at ≥ 1.2 Hz with ≥ 1.2 body lengths, slows and shortens its wave at each of five
     * viscosities between water and its film (3 to 300 mPa·s), and crawls its agar film (770 times water's normal drag) at crawling's ≤ 0.7 Hz
     * and ≤ 0.8 body lengths, the wave running head to tail.
     */
    @Test
    void theSwimCrawlWormSwimsInWaterAdaptsWithViscosityAndCrawlsOnItsAgar() {
        assertSwimsFastAndAdapts(series("swim-crawl", "PROPRIOCEPTIVE", SWIM_CRAWL_VISCOSITIES_MPAS),
                SWIM_CRAWL_VISCOSITIES_MPAS);
        ClipFeatures agar = measure(ModelConfigs.loader().load("swim-crawl", null, List.of()));
        String f = String.format(" agar %.3f Hz, %.3f L, wave fit %.2f", agar.frequencyHz(), agar.wavelengthBodyLengths(),
                agar.waveFit());
        assertTrue(agar.frequencyHz() <= 0.7, f);
        assertTrue(agar.wavelengthBodyLengths() <= 0.8, f);
        assertTrue(agar.waveDirection() > 0, f);
    }

    @Test
    void cpgKeepsItsClockFrequencyInEveryFluidAndOnAgar() {
        WormConfig agar = ModelConfigs.defaults();
        double clock = 1 / agar.cpg().periodS();
        List<ClipFeatures> s = series("CPG");
        s.add(measure(agar));
        s.addAll(series("swim-crawl", "CPG", SWIM_CRAWL_VISCOSITIES_MPAS));
        s.add(measure(ModelConfigs.loader().load("swim-crawl", null, List.of("controller.kind=CPG"))));
        for (ClipFeatures f : s) {
            assertEquals(clock, f.frequencyHz(), EXTRACTOR_TOLERANCE * clock, table(s));
        }
    }

    /**
     * On the film (lateral:axial drag 10) the body follows its own track, so a bend made at the head
     * is mostly the body sliding forward along it: the rhythm is set by the film's axial drag, not
     * its lateral drag (docs/MODEL.md §4.1). Raising only the lateral drag tenfold changes the
     * frequency by less than a tenth of what raising both does; with both tenfold (770 times
     * water's normal drag, between the ≈ 77 of the film's source and the ≈ 10⁴ Fang-Yen et al.
     * 2010 give for agar) the proprioceptive worm crawls at crawling's ≤ 0.7 Hz and ≤ 0.8 body
     * lengths.
     */
    @Test
    void onTheFilmTheProprioceptiveRhythmIsSetByTheAxialDrag() {
        WormConfig base = ModelConfigs.loader().load(null, List.of("controller.kind=PROPRIOCEPTIVE"));
        double lat = base.environment().film().lateralDragNsPerM2();
        double ax = base.environment().film().axialDragNsPerM2();
        ClipFeatures film = measure(base);
        ClipFeatures lateral = measure(ModelConfigs.loader().load(null, List.of("controller.kind=PROPRIOCEPTIVE",
                "environment.film.lateralDragNsPerM2=" + 10 * lat)));
        ClipFeatures both = measure(ModelConfigs.loader().load(null, List.of("controller.kind=PROPRIOCEPTIVE",
                "environment.film.lateralDragNsPerM2=" + 10 * lat, "environment.film.axialDragNsPerM2=" + 10 * ax)));
        String all = String.format(" film %.3f Hz, lateral ×10 %.3f Hz, both ×10 %.3f Hz %.3f L", film.frequencyHz(),
                lateral.frequencyHz(), both.frequencyHz(), both.wavelengthBodyLengths());
        assertTrue(Math.abs(lateral.frequencyHz() - film.frequencyHz())
                < 0.1 * Math.abs(both.frequencyHz() - film.frequencyHz()), all);
        assertTrue(both.frequencyHz() <= 0.7, all);
        assertTrue(both.wavelengthBodyLengths() <= 0.8, all);
    }
}
