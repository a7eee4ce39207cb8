package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.wcon.WconReader;

/**
 * Everything that exists for crawling works for swimming: a proprioceptive worm swimming in water
 * is rendered (the 3D scene, at render's defaults but 25 frames/s for a 1.4 Hz wave), analysed,
 * head-tagged automatically and cut into skeletons that recover the ground truth as a crawling
 * clip's do (docs/VALIDATION.md §7: every point's median error ≤ 1.5 px, both tips' ≤ 2 px); its WCON
 * gives the skeleton file's features; {@code compare} reports it against the simulation and
 * {@code fit} takes it as a target.
 */
class SwimmingPipelineTest {
    /** The extractor measures a sinusoid's frequency within 1 % (docs/FEATURES.md). */
    private static final double EXTRACTOR = 0.01;

    @TempDir
    Path dir;

    private static CliRun ok(String... args) {
        CliRun r = CliRun.of(args);
        assertEquals(0, r.exit(), String.join(" ", args) + ": " + r.err());
        return r;
    }

    @Test
    void aSwimmingClipGoesThroughAnalysisFeaturesCompareAndFit() throws Exception {
        org.wormsim.TestEnvironment.require(RenderCommandTest.glAvailable(), "no OpenGL for offscreen rendering (apt-get install libosmesa6)");
        Path clip = dir.resolve("swim.mp4");
        ok("render", "--medium", "water", "--controller", "proprioceptive", "--seconds", "6", "--fps", "25",
                "--out", clip.toString());
        ok("analyze", clip.toString(), "--out", dir.resolve("body").toString());
        CliRun tag = ok("tag", dir.resolve("body").toString(), "--auto");
        assertTrue(tag.out().contains("every clip tagged with confidence"), tag.out());
        ok("skeletonize", dir.resolve("body").toString(), "--out", dir.resolve("sk").toString());

        SkeletonSeries truth = SkeletonFile.read(dir.resolve("swim.skeleton.csv"));
        SkeletonSeries analysed = SkeletonFile.read(dir.resolve("sk/swim.skeleton.csv"));
        int points = truth.points();
        List<List<Double>> errors = new ArrayList<>();
        for (int i = 0; i < points; i++) {
            errors.add(new ArrayList<>());
        }
        for (int k = 0; k < truth.frames().size(); k++) {
            SkeletonFrame t = truth.frames().get(k);
            SkeletonFrame a = analysed.frames().get(k);
            if (t.ok() && a.ok()) {
                for (int i = 0; i < points; i++) {
                    errors.get(i).add(Math.hypot(t.spine().x(i) - a.spine().x(i), t.spine().y(i) - a.spine().y(i)));
                }
            }
        }
        assertTrue(errors.get(0).size() >= 0.96 * truth.frames().size(), "frames with a line: " + errors.get(0).size());
        StringBuilder medians = new StringBuilder("swimming round trip, median error per point, px:");
        for (int i = 0; i < points; i++) {
            double median = errors.get(i).stream().mapToDouble(Double::doubleValue).sorted().toArray()[errors.get(i).size() / 2];
            medians.append(String.format(java.util.Locale.ROOT, " %.2f", median));
            double limit = i == 0 || i == points - 1 ? 2.0 : 1.5;
            assertTrue(median <= limit, "point " + i + " median error " + median + " px (a wrong head: ≫ 2 px)");
        }
        ClipFeatures ft = FeatureExtractor.extract(truth);
        ClipFeatures fa = FeatureExtractor.extract(analysed);
        System.out.println(medians + String.format(java.util.Locale.ROOT,
                "; frequency truth %.4f, analysed %.4f Hz; wavelength %.3f, %.3f L; %d/%d frames", ft.frequencyHz(),
                fa.frequencyHz(), ft.wavelengthBodyLengths(), fa.wavelengthBodyLengths(), errors.get(0).size(),
                truth.frames().size()));
        assertTrue(ft.frequencyHz() >= 1.2, "swims at " + ft.frequencyHz() + " Hz");
        assertEquals(ft.frequencyHz(), fa.frequencyHz(), EXTRACTOR * ft.frequencyHz(), "analysed frequency");
        ClipFeatures fw = FeatureExtractor.extract(WconReader.read(dir.resolve("sk/swim.wcon")));
        // the skeleton file rounds coordinates to 0.001 px (FORMATS.md), the WCON keeps full precision
        assertEquals(fa.frequencyHz(), fw.frequencyHz(), 1e-5 * fa.frequencyHz(), "the WCON holds the same skeletons");
        assertEquals(fa.wavelengthBodyLengths(), fw.wavelengthBodyLengths(), 1e-5 * fa.wavelengthBodyLengths());

        Path sim = dir.resolve("sim");
        ok("simulate", "--medium", "water", "--controller", "proprioceptive", "--seconds", "6", "--quiet",
                "--out", sim.toString());
        ok("compare", "--sim", sim.toString(), "--video", dir.resolve("sk").toString(), "--out",
                dir.resolve("report").toString());
        assertTrue(Files.readString(dir.resolve("report/index.html")).contains("frequency_hz"), "feature table");

        Path fit = dir.resolve("fit");
        ok("fit", "--target", dir.resolve("sk/swim.skeleton.csv").toString(), "--medium", "water", "--controller",
                "proprioceptive", "--no-default-free", "--free", "controller.proprioceptive.muscleTimeConstantMs=30:120",
                "--evaluations", "8", "--seconds", "5", "--warmup", "1", "--threads", "2", "--out", fit.toString());
        JsonNode fitted = Json.mapper().readTree(fit.resolve("fitted.json").toFile());
        assertEquals("FLUID", fitted.at("/environment/medium").asText(), fitted.toString());
        assertTrue("proprioceptive".equalsIgnoreCase(fitted.at("/controller/kind").asText()), fitted.toString());
    }
}
