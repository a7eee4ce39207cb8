package org.wormsim.microscope;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.analyzer.PathDistance;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.render.GlAssumptions;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * The camera setups the analyzer was not built with, rendered with ground truth and analysed end to
 * end by the clip pipeline at its defaults: a worm with a light core inside a dark rim, a halo
 * and strongly uneven light; a worm 5 px wide; a tracking camera keeping the worm centred while the
 * plate slides. In each, at least 96 % of the frames with the whole worm in view give a centre line
 * whose truth points lie a median ≤ 2 px from it and whose length is within 15 % of the truth's, and
 * each end's median distance to its true tip is ≤ 2 px (the limits of docs/VALIDATION.md §7,
 * "Rendered clips with ground truth": 2 px median at the tips is the round trip's limit, 15 % the reference clips' length limit).
 */
@org.junit.jupiter.api.TestInstance(org.junit.jupiter.api.TestInstance.Lifecycle.PER_CLASS)
class UnseenSetupsTest {
    static final double MAX_MEDIAN_PX = 2;
    static final double MAX_LENGTH_ERROR = 0.15;
    static final double MAX_TIP_PX = 2;
    static final double MIN_GOOD_FRACTION = 0.96;

    /** How a clip's frames compare with the truth. */
    record Agreement(int good, int frames, double medianPointPx, double medianHeadPx, double medianTailPx,
            double worstTipPx, int tipsOver, String statuses) {
        double fraction() {
            return frames == 0 ? 0 : good / (double) frames;
        }

        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%d of %d frames good (%.1f %%), median point error %.2f px, median tip error"
                    + " %.2f / %.2f px (head / tail), worst tip %.2f px, %d tips over %.0f px; %s", good, frames,
                    100 * fraction(), medianPointPx, medianHeadPx, medianTailPx, worstTipPx, tipsOver, MAX_TIP_PX, statuses);
        }
    }

    /** Compares each frame the truth has the whole worm in with the analysed path of the same frame. */
    static Agreement agreement(SkeletonSeries truth, CentreLineRecording rec) {
        int good = 0;
        int frames = 0;
        List<Double> points = new ArrayList<>();
        List<Double> heads = new ArrayList<>();
        List<Double> tails = new ArrayList<>();
        java.util.Map<String, Integer> statuses = new java.util.TreeMap<>();
        for (CentreLineFrame f : rec.frames()) {
            statuses.merge(f.status().name().toLowerCase(Locale.ROOT), 1, Integer::sum);
        }
        for (int k = 0; k < truth.frames().size(); k++) {
            SkeletonFrame t = truth.frames().get(k);
            if (!t.ok()) {
                continue;
            }
            frames++;
            CentreLineFrame a = rec.frames().get(k);
            if (!a.ok()) {
                continue;
            }
            Spine ts = t.spine();
            Spine p = a.pathPx();
            int last = ts.size() - 1;
            double keep = Math.hypot(p.x(0) - ts.x(0), p.y(0) - ts.y(0))
                    + Math.hypot(p.x(p.size() - 1) - ts.x(last), p.y(p.size() - 1) - ts.y(last));
            double swap = Math.hypot(p.x(0) - ts.x(last), p.y(0) - ts.y(last))
                    + Math.hypot(p.x(p.size() - 1) - ts.x(0), p.y(p.size() - 1) - ts.y(0));
            if (swap < keep) {
                p = p.reversed();
            }
            double[] d = new double[ts.size()];
            for (int i = 0; i < d.length; i++) {
                d[i] = PathDistance.nearest(ts.x(i), ts.y(i), p)[0];
                points.add(d[i]);
            }
            Arrays.sort(d);
            double head = Math.hypot(p.x(0) - ts.x(0), p.y(0) - ts.y(0));
            double tail = Math.hypot(p.x(p.size() - 1) - ts.x(last), p.y(p.size() - 1) - ts.y(last));
            heads.add(head);
            tails.add(tail);
            if (d[d.length / 2] <= MAX_MEDIAN_PX && Math.abs(p.length() / ts.length() - 1) <= MAX_LENGTH_ERROR) {
                good++;
            }
        }
        List<Double> tips = new ArrayList<>(heads);
        tips.addAll(tails);
        return new Agreement(good, frames, median(points), median(heads), median(tails),
                tips.stream().mapToDouble(Double::doubleValue).max().orElse(Double.NaN),
                (int) tips.stream().filter(x -> x > MAX_TIP_PX).count(), "statuses " + statuses);
    }

    private static double median(List<Double> v) {
        double[] a = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return a.length == 0 ? Double.NaN : a[a.length / 2];
    }

    /** A rendered clip, analysed at the defaults: its truth and centre-line file. */
    record Clip(String name, String setup, MicroscopeClip.Settings settings, SkeletonSeries truth, Path centreLineFile) {
    }

    private static final java.util.Map<String, MicroscopeClip.Settings> CLIPS = new java.util.LinkedHashMap<>();

    static {
        CLIPS.put("fixed", new MicroscopeClip.Settings(8, 5, 640, 480, 4, Camera.FIXED, 11, Appearance.standard()));
        CLIPS.put("follow", new MicroscopeClip.Settings(8, 5, 640, 480, 4, Camera.FOLLOW, 7, Appearance.standard()));
        CLIPS.put("light-core", new MicroscopeClip.Settings(6, 5, 640, 480, 4, Camera.FIXED, 3,
                new Appearance(0.6, 0.75, 8, 0.92, 0.35, 0.3)));
        CLIPS.put("five-px", new MicroscopeClip.Settings(8, 5, 192, 144, 16, Camera.FIXED, 5, Appearance.standard()));
    }

    private static final java.util.Map<String, String> SETUPS = java.util.Map.of(
            "fixed", "rendered: fixed camera, 640×480, 4 µm/px, 8 s",
            "follow", "rendered: tracking camera (worm centred), 640×480, 4 µm/px, 8 s",
            "light-core", "rendered: light core in a dark rim, halo, uneven light, 6 s",
            "five-px", "rendered: worm 5 px wide (16 µm/px), 8 s");

    /** One folder for the whole class, so each clip is rendered and analysed once. */
    @TempDir
    static Path dir;
    private final java.util.Map<String, Clip> rendered = new java.util.HashMap<>();

    /** The clip {@code name}, rendered and analysed once for this class. */
    private Clip clip(String name) throws Exception {
        if (!rendered.containsKey(name)) {
            GlAssumptions.assumeOffscreenGl();
            MicroscopeClip.Settings s = CLIPS.get(name);
            Path clip = dir.resolve(name + ".avi");
            SkeletonSeries truth = SyntheticClips.render(s, clip);
            Path out = dir.resolve("bodies");
            SyntheticClips.analyze(clip, out, s.fps());
            rendered.put(name, new Clip(name, SETUPS.get(name), s, truth, out.resolve(name + org.wormsim.io.CentreLineFile.SUFFIX)));
        }
        return rendered.get(name);
    }

    private Agreement check(String name) throws Exception {
        Clip c = clip(name);
        Agreement r = agreement(c.truth(), org.wormsim.io.CentreLineFile.read(c.centreLineFile()));
        System.out.println(name + ": " + r);
        assertTrue(r.frames() >= 0.9 * c.truth().frames().size(), name + ": too few frames with the whole worm: " + r);
        assertTrue(r.fraction() >= MIN_GOOD_FRACTION, name + ": " + r);
        assertTrue(r.medianHeadPx() <= MAX_TIP_PX && r.medianTailPx() <= MAX_TIP_PX, name + ": " + r);
        return r;
    }

    @Test
    void aWormWithALightCoreInsideADarkRimIsFilledNotTakenForALoop() throws Exception {
        check("light-core");
    }

    @Test
    void aWormFivePixelsWideKeepsItsTipsOnTheBodyAxis() throws Exception {
        check("five-px");
    }

    @Test
    void aTrackingCameraWithTheWormCentredGivesTheSameCentreLines() throws Exception {
        check("follow");
    }

    /** The real clips of data/ in the head-choice table: name → {setup, clip, analyzer settings}. */
    private static final String[][] REAL = {
        {"wormpose-sample", "real: wormpose crops, 500 frames at 15/s (Tierpsy heads)", "data/wormpose-sample/frames", "input.fps=15"},
        {"broekmans-s1", "real: Broekmans S1 left panel, frames 0–180, tracking camera (ElegansBot kymogram)",
            "data/broekmans-omega-turn/Video_S1_omega_turn.avi", "input.roi=25,61,691,515", "input.frames=\"0:180\""},
        {"tierpsy-lowres", "real: Tierpsy test clip, light worm on black, 128×96 (no reference)", "data/tierpsy-lowres/test.avi"},
    };

    /** Allowed difference from the table's figures: software GL and the video encoders may differ in the last bits between machines. */
    static final double TABLE_TOLERANCE = 0.10;

    /**
     * docs/TAGGING.md's table of every clip the project has: {@code tag --auto}'s head (right or
     * wrong by the clip's reference), its confidence and cues; no clip at confidence ≥ 0.7 has the
     * wrong head, and every clip below it is in the summary's list for a person.
     */
    @Test
    void headChoiceOfEveryClipIsTheOneDocumentedAndNeverConfidentlyWrong() throws Exception {
        Path bodies = dir.resolve("bodies");
        for (String n : CLIPS.keySet()) {
            clip(n);
        }
        for (String[] r : REAL) {
            java.util.List<String> args = new ArrayList<>(List.of(r).subList(3, r.length));
            Path out = dir.resolve("real-" + r[0]);
            SyntheticClips.analyze(Path.of(r[2]), out, Double.NaN, args.toArray(String[]::new));
            try (var files = java.nio.file.Files.list(out)) {
                for (Path f : files.filter(x -> x.toString().endsWith(org.wormsim.io.CentreLineFile.SUFFIX)).toList()) {
                    java.nio.file.Files.copy(f, bodies.resolve(r[0] + org.wormsim.io.CentreLineFile.SUFFIX));
                }
            }
        }
        String said = ClipPipeline.tagAuto(bodies);
        String doc = java.nio.file.Files.readString(Path.of("docs/TAGGING.md"));
        StringBuilder table = new StringBuilder();
        List<String> names = new ArrayList<>(CLIPS.keySet());
        for (String[] r : REAL) {
            names.add(r[0]);
        }
        for (String name : names) {
            Path f = bodies.resolve(name + org.wormsim.io.CentreLineFile.SUFFIX);
            CentreLineRecording rec = org.wormsim.io.CentreLineFile.read(f);
            org.wormsim.headtag.AutoHead.Choice c = org.wormsim.headtag.AutoHead.choose(rec);
            String head = HeadReference.verdict(name, rec, rendered.containsKey(name) ? rendered.get(name).truth() : null);
            String setup = rendered.containsKey(name) ? SETUPS.get(name)
                    : java.util.Arrays.stream(REAL).filter(r -> r[0].equals(name)).findFirst().orElseThrow()[1];
            String row = String.format(Locale.ROOT, "| `%s` | %s | %s | %.2f | %s |", name, setup, head,
                    rec.headTag().confidence(), c.cues().forChosenHead().describe());
            table.append(row).append('\n');
            assertTrue(!(rec.headTag().confidence() >= org.wormsim.headtag.AutoHead.PERSON_BELOW) || !head.equals("wrong"),
                    "confidently wrong: " + row);
            assertTrue(rec.headTag().confidence() >= org.wormsim.headtag.AutoHead.PERSON_BELOW || said.contains("  " + f + "\n"),
                    "a low-confidence clip is listed for a person: " + said);
        }
        System.out.print("head-choice table:\n" + table);
        for (String row : table.toString().split("\n")) {
            String key = row.substring(0, row.indexOf(" |", 2) + 2);
            int at = doc.indexOf("\n" + key);
            assertTrue(at >= 0, "docs/TAGGING.md has no row " + key + "; measured:\n" + table);
            String documented = doc.substring(at + 1, doc.indexOf('\n', at + 1));
            assertTrue(sameRow(documented, row), "docs/TAGGING.md says\n" + documented + "\nmeasured\n" + row);
        }
    }

    /** Same words, and every number within {@link #TABLE_TOLERANCE}. */
    static boolean sameRow(String documented, String measured) {
        java.util.regex.Pattern num = java.util.regex.Pattern.compile("[+−-]?\\d+\\.\\d+");
        if (!num.matcher(documented).replaceAll("#").equals(num.matcher(measured).replaceAll("#"))) {
            return false;
        }
        java.util.regex.Matcher a = num.matcher(documented);
        java.util.regex.Matcher b = num.matcher(measured);
        while (a.find() && b.find()) {
            double x = Double.parseDouble(a.group().replace('−', '-'));
            double y = Double.parseDouble(b.group().replace('−', '-'));
            if (Math.abs(x - y) > TABLE_TOLERANCE + 1e-9) {
                return false;
            }
        }
        return true;
    }
}
