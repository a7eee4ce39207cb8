package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.features.Measurement;
import org.wormsim.features.MotionThresholds;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.ClipLoader;
import org.wormsim.io.ModelConfigs;
import org.wormsim.report.ComparisonReport;
import org.wormsim.sim.HeadlessRun;
import org.wormsim.sim.ProgressListener;
import org.wormsim.skeleton.Bends;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Real clips measured against someone else's measurement: analysed, tagged automatically and skeletonized,
 * checked against the ElegansBot kymogram (Broekmans clip) and Tierpsy centre lines (wormpose).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class RealFootageTest {
    /** The project's copies of the reference clips and their reference data (data/README.md). */
    private static final Path DATA = Path.of("data");

    /** Outputs shared by the tests of this class (the Broekmans analysis). */
    private Path shared;
    private SkeletonSeries broekmans;
    private Path broekmansSkeletons;

    @BeforeAll
    void classFolder(@TempDir Path dir) {
        shared = dir;
    }

    /**
     * Broekmans left panel, frames 0–180, analysed with the default settings (stage motion: auto),
     * auto-tagged and cut into 25 equal pieces, once.
     */
    private SkeletonSeries broekmans() {
        if (broekmans == null) {
            Path video = DATA.resolve("broekmans-omega-turn/Video_S1_omega_turn.avi");
            broekmans = pipeline(shared.resolve("broekmans"), video, "input.roi=25,61,691,515", "input.frames=\"0:180\"");
            broekmansSkeletons = shared.resolve("broekmans/sk");
        }
        return broekmans;
    }

    /** {@code clip} analysed with {@code sets}, tagged automatically and cut into 25 equal pieces. */
    private static SkeletonSeries pipeline(Path dir, Path clip, String... sets) {
        return ClipPipeline.run(dir, clip, ClipPipeline.settings(sets), Segmentation.uniform(25));
    }

    /**
     * r ≥ 0.8 over all joints × frames, at the analyzer's default settings (measured 0.942; the 3×3
     * opening keeps most of the worm's track, a dark groove behind its tail, out of the mask, and
     * the frames whose path still runs out along it are refitted). The head end, and with it
     * {@code --auto}, agrees: reversed, r stays below 0.2 (measured 0.164).
     */
    @Test
    void broekmansJointAnglesFollowTheElegansBotKymogramWithTheAutoHead() throws Exception {
        SkeletonSeries s = broekmans();
        Map<Integer, double[]> ref = Bends.elegansBotKymogram();
        List<Double> ours = new ArrayList<>();
        List<Double> reversed = new ArrayList<>();
        List<Double> theirs = new ArrayList<>();
        for (SkeletonFrame f : s.frames()) {
            if (!f.ok()) {
                continue;
            }
            for (int j = 1; j <= 24; j++) {
                ours.add(Bends.bend(f.spine(), j));
                reversed.add(-Bends.bend(f.spine().reversed(), j));
                theirs.add(ref.get(f.index())[j - 1]);
            }
        }

        // ElegansBot's angles have our sign (both from image coordinates, same turning sense): a
        // mirrored bend would correlate near −0.9 and must fail
        double r = Bends.pearson(ours, theirs);
        double rFlipped = Math.abs(Bends.pearson(reversed, theirs));

        assertTrue(s.okCount() >= 170, "skeletons in " + s.okCount() + " of 181 frames");
        assertTrue(r >= 0.8, "joint-angle correlation " + r);
        assertTrue(rFlipped < 0.2, "with head and tail swapped r = " + rFlipped + ": the auto head is right");
        System.out.printf("broekmans: r = %.3f (head and tail swapped: %.3f), %d frames%n", r, rFlipped, s.okCount());
    }

    /**
     * The camera follows the Broekmans worm, so in image coordinates its centroid barely moves;
     * {@code analyze} sees the background move in the first 2 s and measures the stage motion
     * without being asked (phase correlation of the background), so the skeletons are on the plate
     * and the worm crawls (measured: net 8 px in the image, 236 px on the plate over 5.6 s).
     */
    @Test
    void stageMotionIsMeasuredUnaskedAndPutsTheBroekmansWormOnThePlate(@TempDir Path dir) throws Exception {
        SkeletonSeries plate = broekmans();
        SkeletonSeries image = pipeline(dir, DATA.resolve("broekmans-omega-turn/Video_S1_omega_turn.avi"),
                "input.roi=25,61,691,515", "input.frames=\"0:180\"", "stage.mode=off");

        assertTrue(plate.provenance().get("frame_of_reference").startsWith("plate"));
        assertTrue(CentreLineFile.readHeader(shared.resolve("broekmans/body/Video_S1_omega_turn.body.txt")).get("stage_motion")
                .startsWith("stage motion measured (auto"), "the centre-line file says why");
        assertTrue(image.provenance().get("frame_of_reference").startsWith("image"));
        double inImage = netDisplacement(image);
        double onPlate = netDisplacement(plate);
        assertTrue(inImage < 30, "camera follows the worm: " + inImage + " px in the image");
        assertTrue(onPlate > 150, "on the plate the worm crawls: " + onPlate + " px");
        System.out.printf("broekmans net centroid displacement: image %.1f px, plate %.1f px%n", inImage, onPlate);
    }

    private static double netDisplacement(SkeletonSeries s) {
        List<double[]> c = new ArrayList<>();
        for (SkeletonFrame f : s.frames()) {
            if (f.ok()) {
                double x = 0;
                double y = 0;
                for (int i = 0; i < f.spine().size(); i++) {
                    x += f.spine().x(i) / f.spine().size();
                    y += f.spine().y(i) / f.spine().size();
                }
                c.add(new double[] {x, y});
            }
        }
        return Math.hypot(c.get(c.size() - 1)[0] - c.get(0)[0], c.get(c.size() - 1)[1] - c.get(0)[1]);
    }

    @Test
    void autoHeadOnWormposeAgreesWithTierpsyHeads(@TempDir Path dir) throws Exception {
        Path frames = DATA.resolve("wormpose-sample/frames");
        SkeletonSeries s = pipeline(dir, frames, "input.fps=15");
        Map<Integer, double[]> tierpsy = new HashMap<>();
        for (String line : Files.readAllLines(DATA.resolve("wormpose-sample/skeletons.csv")).subList(1, 501)) {
            String[] c = line.split(",", -1);
            if (!c[1].isEmpty()) {
                tierpsy.put(Integer.parseInt(c[0]), new double[] {Double.parseDouble(c[1]), Double.parseDouble(c[2]),
                        Double.parseDouble(c[103]), Double.parseDouble(c[104])});
            }
        }
        int agree = 0;
        int compared = 0;
        for (SkeletonFrame f : s.frames()) {
            double[] t = tierpsy.get(f.index());
            if (!f.ok() || t == null) {
                continue;
            }
            Spine p = f.spine();
            int last = p.size() - 1;
            double same = Math.hypot(p.x(0) - t[0], p.y(0) - t[1]) + Math.hypot(p.x(last) - t[2], p.y(last) - t[3]);
            double swapped = Math.hypot(p.x(0) - t[2], p.y(0) - t[3]) + Math.hypot(p.x(last) - t[0], p.y(last) - t[1]);
            compared++;
            agree += same < swapped ? 1 : 0;
        }

        HeadTag tag = CentreLineFile.read(dir.resolve("body/frames.body.txt")).headTag();
        assertEquals(HeadTag.Source.AUTO, tag.source());
        assertTrue(compared >= 200, "frames compared " + compared);
        assertTrue(agree >= 0.95 * compared, "head agrees with Tierpsy in " + agree + " of " + compared + " frames");
        System.out.printf("wormpose: head agrees with Tierpsy in %d of %d frames, confidence %.2f%n", agree, compared,
                tag.confidence());
        assertTrue(s.lineCount() >= 0.99 * s.frames().size(), "centre lines in " + s.lineCount() + " of 500 frames");
        System.out.printf("wormpose: centre lines in %d of %d frames (%d coiled)%n", s.lineCount(), s.frames().size(),
                s.count(FrameStatus.COILED));
    }

    /**
     * Through the Broekmans worm's omega turn (frames 342–377 are loop or too_short for the
     * skeleton path) the pose fit gives every one of them a line, and at least 99 % of the clip's
     * frames have one after tagging (the auto head leaves a few undecided); the coiled frames' bend
     * angles, the auto head's end first, follow ElegansBot's kymogram at r ≥ 0.7, and over all
     * frames 330–390 at r ≥ 0.85 (docs/VALIDATION.md §7, "Coils"; 0.833 before clean paths whose
     * end moved too fast were checked against the frame before, {@code coils.maxEndSpeedLengthsPerS}:
     * the hooked head of frames 335–341 cut short by the skeleton path). Printed too: how fast an
     * end moves between consecutive ok frames, the figure that setting is set against.
     */
    @Test
    void broekmansOmegaTurnHasACentreLineInEveryFrame(@TempDir Path dir) throws Exception {
        SkeletonSeries s = pipeline(dir, DATA.resolve("broekmans-omega-turn/Video_S1_omega_turn.avi"),
                "input.roi=25,61,691,515");
        Map<Integer, double[]> ref = Bends.elegansBotKymogram();
        List<Double> ours = new ArrayList<>();
        List<Double> theirs = new ArrayList<>();
        List<Double> oursCoiled = new ArrayList<>();
        List<Double> theirsCoiled = new ArrayList<>();
        for (SkeletonFrame f : s.frames()) {
            if (f.hasLine() && f.index() >= 330 && f.index() <= 390) {
                for (int j = 1; j <= 24; j++) {
                    ours.add(Bends.bend(f.spine(), j));
                    theirs.add(ref.get(f.index())[j - 1]);
                    if (f.status() == FrameStatus.COILED) {
                        oursCoiled.add(Bends.bend(f.spine(), j));
                        theirsCoiled.add(ref.get(f.index())[j - 1]);
                    }
                }
            }
        }
        assertTrue(s.lineCount() >= 0.99 * s.frames().size(), "centre lines in " + s.lineCount() + " of 600 frames");
        assertTrue(s.count(FrameStatus.COILED) >= 30, "coiled frames " + s.count(FrameStatus.COILED));
        assertTrue(Bends.pearson(oursCoiled, theirsCoiled) >= 0.7, "coiled frames against the kymogram: r = "
                + Bends.pearson(oursCoiled, theirsCoiled));
        assertTrue(Bends.pearson(ours, theirs) >= 0.85, "frames 330-390 against the kymogram: r = " + Bends.pearson(ours, theirs));
        System.out.printf("broekmans turn: centre lines in %d of %d frames (%d coiled); frames 330-390: r = %.3f,"
                + " their coiled frames alone r = %.3f%n", s.lineCount(), s.frames().size(), s.count(FrameStatus.COILED),
                Bends.pearson(ours, theirs), Bends.pearson(oursCoiled, theirsCoiled));
        double[] speeds = endSpeedsLengthsPerS(s);
        System.out.printf("broekmans: an end's speed between consecutive ok frames, body lengths/s: median %.2f,"
                + " 95th percentile %.2f, largest %.2f, over %d pairs (coils.maxEndSpeedLengthsPerS: 2)%n",
                speeds[speeds.length / 2], speeds[(int) (0.95 * speeds.length)], speeds[speeds.length - 1], speeds.length);
    }

    /**
     * For each pair of consecutive ok frames, how far the farther end moved after the centroid's
     * shift, over the line's length and the time between them, sorted, body lengths/s (as {@code
     * coils.maxEndSpeedLengthsPerS} measures it).
     */
    private static double[] endSpeedsLengthsPerS(SkeletonSeries s) {
        List<Double> out = new ArrayList<>();
        for (int k = 1; k < s.frames().size(); k++) {
            SkeletonFrame a = s.frames().get(k - 1);
            SkeletonFrame b = s.frames().get(k);
            if (!a.ok() || !b.ok() || b.index() != a.index() + 1) {
                continue;
            }
            Spine p = a.spine();
            Spine q = b.spine();
            int last = p.size() - 1;
            double dx = 0;
            double dy = 0;
            double length = 0;
            for (int i = 0; i <= last; i++) {
                dx += (q.x(i) - p.x(i)) / p.size();
                dy += (q.y(i) - p.y(i)) / p.size();
                length += i == 0 ? 0 : Math.hypot(p.x(i) - p.x(i - 1), p.y(i) - p.y(i - 1));
            }
            double head = Math.hypot(q.x(0) - p.x(0) - dx, q.y(0) - p.y(0) - dy);
            double tail = Math.hypot(q.x(last) - p.x(last) - dx, q.y(last) - p.y(last) - dy);
            out.add(Math.max(head, tail) / length / (b.timeS() - a.timeS()));
        }
        return out.stream().mapToDouble(Double::doubleValue).sorted().toArray();
    }

    @Test
    void compareOfA30SecondSimulationWithTheBroekmansClipWritesPlotsWithData(@TempDir Path dir) throws Exception {
        broekmans();
        HeadlessRun.run(ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR")), 30, 25, null,
                dir.resolve("run"), false, false, ProgressListener.NONE);

        ComparisonReport.Outcome r = new ComparisonReport(new ClipLoader(List.of()),
                new Measurement(MotionThresholds.DEFAULT, false, 3)).write(List.of(dir.resolve("run")),
                List.of(broekmansSkeletons), dir.resolve("report"));

        assertEquals(List.of(), r.failed());
        try (var pngs = Files.list(dir.resolve("report"))) {
            List<Path> images = pngs.filter(p -> p.toString().endsWith(".png")).sorted().toList();
            assertEquals(5, images.size(), images.toString());
            for (Path png : images) {
                java.awt.image.BufferedImage img = javax.imageio.ImageIO.read(png.toFile());
                java.util.Set<Integer> colours = new java.util.HashSet<>();
                for (int y = 0; y < img.getHeight(); y += 2) {
                    for (int x = 0; x < img.getWidth(); x += 2) {
                        colours.add(img.getRGB(x, y));
                    }
                }
                assertTrue(colours.size() > 40, png.getFileName() + " shows data (" + colours.size() + " colours)");
            }
        }
        assertTrue(Files.readString(dir.resolve("report/index.html")).contains("Video_S1_omega_turn"));
    }
}
