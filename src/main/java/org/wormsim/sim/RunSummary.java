package org.wormsim.sim;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.Locale;
import org.wormsim.base.Json;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.model.WormConfig;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * The one-screen summary of a run, measured on the recorded skeletons by the same feature code
 * that measures filmed worms (docs/FEATURES.md).
 */
public final class RunSummary {
    private final ClipFeatures features;
    private final Recording rec;
    private final int joints;

    private RunSummary(ClipFeatures features, Recording rec, int joints) {
        this.features = features;
        this.rec = rec;
        this.joints = joints;
    }

    public static RunSummary of(WormConfig cfg, Recording rec, double fps) {
        SkeletonSeries s = new SkeletonSeries(LengthUnit.UM, cfg.body().segmentCount() + 1, fps, "simulated joints",
                java.util.Map.of(), rec.frames());
        return new RunSummary(rec.frames().size() >= 2 ? FeatureExtractor.extract(s) : null, rec,
                cfg.body().jointCount());
    }

    /** The features of the run, or null when fewer than two frames were recorded. */
    public ClipFeatures features() {
        return features;
    }

    public ObjectNode toJson() {
        ObjectNode n = Json.mapper().createObjectNode();
        n.put("framesRecorded", rec.frames().size());
        if (features == null) {
            return n;
        }
        put(n, "durationS", features.durationS());
        put(n, "distanceTravelledUm", features.distanceTravelledUm());
        put(n, "netDisplacementUm", features.netDisplacementUm());
        put(n, "meanForwardSpeedUmPerS", features.meanForwardSpeedUmPerS());
        put(n, "frequencyHz", features.frequencyHz());
        put(n, "amplitudePercent", features.amplitudePercent());
        put(n, "wavelengthBodyLengths", features.wavelengthBodyLengths());
        put(n, "meanAbsBendJoints4to10Rad", meanAbsBend(4, 10));
        put(n, "meanAbsBendJoints19to24Rad", meanAbsBend(19, Math.min(24, joints)));
        return n;
    }

    /** Mean over joints {@code from} … {@code to} (1-based) of the mean |bend|, rad. */
    public double meanAbsBend(int from, int to) {
        return features.meanAbsBendRad(from, to);
    }

    private static void put(ObjectNode n, String key, double v) {
        if (Double.isFinite(v)) {
            n.put(key, Math.round(v * 1e4) / 1e4);
        } else {
            n.putNull(key);
        }
    }

    /** Human-readable summary for the terminal. */
    public String text(Path out) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "wormsim simulate: %d frames%s -> %s%n", rec.frames().size(),
                rec.complete() ? "" : " (stopped early)", out));
        if (features == null) {
            return b.toString();
        }
        b.append(String.format(Locale.ROOT, "  simulated time          %8.2f s%n", features.durationS()));
        b.append(String.format(Locale.ROOT, "  distance travelled      %8.1f µm (net %.1f µm)%n",
                features.distanceTravelledUm(), features.netDisplacementUm()));
        b.append(String.format(Locale.ROOT, "  mean forward speed      %8.1f µm/s%n", features.meanForwardSpeedUmPerS()));
        b.append(String.format(Locale.ROOT, "  body-wave frequency     %8.3f Hz%n", features.frequencyHz()));
        b.append(String.format(Locale.ROOT, "  amplitude               %8.1f %% of length%n", features.amplitudePercent()));
        b.append(String.format(Locale.ROOT, "  wavelength              %8.2f body lengths%n", features.wavelengthBodyLengths()));
        b.append(String.format(Locale.ROOT, "  mean |bend| joints 4-10 %8.3f rad, joints 19-24 %.3f rad%n",
                meanAbsBend(4, 10), meanAbsBend(19, Math.min(24, joints))));
        return b.toString();
    }
}
