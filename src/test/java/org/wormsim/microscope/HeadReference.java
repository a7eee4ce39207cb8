package org.wormsim.microscope;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.headtag.HeadTracker;
import org.wormsim.headtag.RunCheck;
import org.wormsim.skeleton.Bends;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.Segmentation;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Skeletonizer;
import org.wormsim.skeleton.Spine;

/**
 * Whether a clip's head tag is right, by the clip's own reference (data/README.md): a rendered
 * clip's ground truth (the tagged end is nearer the true head than the true tail in the tagged
 * frame); for the wormpose crops, Tierpsy's centre lines (head first; most frames, oriented from
 * the tag as skeletonize orients them, have our head at their head); for the Broekmans clip,
 * ElegansBot's kymogram (head first; our bends correlate better with it than the bends of the
 * other orientation). "no reference" otherwise.
 */
final class HeadReference {
    private HeadReference() {
    }

    static String verdict(String name, CentreLineRecording rec, SkeletonSeries truth) throws Exception {
        if (truth != null) {
            SkeletonFrame t = truth.frames().get(rec.headTag().frame());
            Spine s = t.spine();
            double toHead = Math.hypot(rec.headTag().xPx() - s.x(0), rec.headTag().yPx() - s.y(0));
            double toTail = Math.hypot(rec.headTag().xPx() - s.x(s.size() - 1), rec.headTag().yPx() - s.y(s.size() - 1));
            return toHead < toTail ? "right" : "wrong";
        }
        List<CentreLineFrame> oriented = RunCheck.apply(new HeadTracker().track(rec.frames(), rec.headTag()), rec.fps()).frames();
        return switch (name) {
            case "wormpose-sample" -> wormpose(oriented) ? "right" : "wrong";
            case "broekmans-s1" -> broekmans(rec, oriented) ? "right" : "wrong";
            default -> "no reference";
        };
    }

    private static boolean wormpose(List<CentreLineFrame> oriented) throws Exception {
        Map<Integer, double[]> tierpsy = new HashMap<>();
        List<String> lines = Files.readAllLines(Path.of("data/wormpose-sample/skeletons.csv"));
        for (String line : lines.subList(1, lines.size())) {
            String[] c = line.split(",", -1);
            if (!c[1].isEmpty()) {
                tierpsy.put(Integer.parseInt(c[0]), new double[] {Double.parseDouble(c[1]), Double.parseDouble(c[2])});
            }
        }
        int agree = 0;
        int compared = 0;
        for (CentreLineFrame f : oriented) {
            double[] h = tierpsy.get(f.index());
            if (f.ok() && h != null) {
                Spine p = f.pathPx();
                compared++;
                agree += Math.hypot(p.x(0) - h[0], p.y(0) - h[1]) < Math.hypot(p.x(p.size() - 1) - h[0],
                        p.y(p.size() - 1) - h[1]) ? 1 : 0;
            }
        }
        return 2 * agree > compared;
    }

    private static boolean broekmans(CentreLineRecording rec, List<CentreLineFrame> oriented) throws Exception {
        Map<Integer, double[]> ref = Bends.elegansBotKymogram();
        CentreLineRecording o = new CentreLineRecording(rec.source(), rec.frameWidthPx(), rec.frameHeightPx(), rec.roi(), rec.fps(),
                rec.umPerPx(), rec.provenance(), oriented, rec.headTag());
        List<Double> ours = new ArrayList<>();
        List<Double> other = new ArrayList<>();
        List<Double> theirs = new ArrayList<>();
        for (SkeletonFrame f : Skeletonizer.of(o, Segmentation.uniform(25), Map.of()).frames()) {
            if (f.ok()) {
                for (int j = 1; j <= 24; j++) {
                    ours.add(Bends.bend(f.spine(), j));
                    other.add(-Bends.bend(f.spine().reversed(), j));
                    theirs.add(ref.get(f.index())[j - 1]);
                }
            }
        }
        return Bends.pearson(ours, theirs) > Bends.pearson(other, theirs);
    }
}
