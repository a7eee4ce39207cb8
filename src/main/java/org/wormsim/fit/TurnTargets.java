package org.wormsim.fit;

import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.wormsim.base.InputException;
import org.wormsim.features.ClipFeatures;
import org.wormsim.features.FeatureExtractor;
import org.wormsim.features.MotionEvent;
import org.wormsim.features.TurnEvent;
import org.wormsim.features.TurnEvents;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Turn targets ({@code --motion turn}, docs/FIT.md "Turn targets"): a clip's first turn event
 * ({@link TurnEvents}) read as four features, so that the model's own turn ({@code cpg.turn}) can
 * be fitted to a real one. The simulated worm is run with the clip's schedule ({@link TurnSchedule}):
 * a reversal where the clip's reversal before the turn starts, and its own turn's forward wave
 * where that reversal ends (the model's turn ends a reversal, as real omega turns do), or, with no
 * reversal before the turn, where the clip's turn motion state starts. Clip and run are measured
 * by this one function ({@link #measure}):
 * <ul>
 * <li>{@link Feature#TURN_LAG}: the event's start minus the end of the backward stretch before it, s;</li>
 * <li>{@link Feature#TURN_DURATION}: the event's duration (head in contact with the body), s;</li>
 * <li>{@link Feature#TURN_DEPTH}: its bend depth, the largest angle the line turns through, degrees;</li>
 * <li>{@link Feature#TURN_REORIENTATION}: the size of its reorientation, degrees (its sign depends
 * on which side is ventral, which a clip does not record).</li>
 * </ul>
 * A single event has no spread of its own: each scale is {@value #RELATIVE_SCALE} of the value, and
 * at least {@value #MIN_FRAMES} frame intervals for the times and {@value #MIN_DEGREES}° for the angles.
 */
final class TurnTargets {
    /** The relative scale of every turn feature. */
    static final double RELATIVE_SCALE = 0.1;
    /** The smallest scale of a turn time, frame intervals: a contact threshold places an event's ends to a frame or two. */
    static final double MIN_FRAMES = 2;
    /** The smallest scale of a turn angle, degrees. */
    static final double MIN_DEGREES = 5;

    private TurnTargets() {
    }

    /** The turn target of clip {@code s} ({@code name}, frames described by {@code range}). */
    static Target of(String file, String name, SkeletonSeries s, String range) {
        ClipFeatures cf = FeatureExtractor.extract(s);
        List<TurnEvent> turns = TurnEvents.detect(s);
        if (turns.isEmpty()) {
            throw new InputException(file + ": target " + name + " has no turn event in " + range + " (--motion turn)");
        }
        TurnEvent e = turns.get(0);
        double frame = 1 / s.fps();
        TurnSchedule sc = TurnSchedule.of(cf, e, s.frames().get(s.frames().size() - 1).timeS() + frame);
        Map<Feature, double[]> v = measure(s, cf);
        Map<Feature, Goal> goals = new EnumMap<>(Feature.class);
        Map<Feature, String> unusable = new LinkedHashMap<>();
        for (Feature f : List.of(Feature.TURN_LAG, Feature.TURN_DURATION, Feature.TURN_DEPTH, Feature.TURN_REORIENTATION)) {
            double x = v.get(f)[0];
            boolean time = f == Feature.TURN_LAG || f == Feature.TURN_DURATION;
            double scale = Math.max(RELATIVE_SCALE * Math.abs(x), time ? MIN_FRAMES * frame : MIN_DEGREES);
            if (!Double.isFinite(x)) {
                unusable.put(f, f == Feature.TURN_LAG ? "no backward stretch before the turn" : "not measurable in the target");
                continue;
            }
            goals.put(f, new Goal(new double[] {x}, new double[] {scale}, time
                    ? String.format(Locale.ROOT, "10 %% of the value, at least %.0f frame intervals", MIN_FRAMES)
                    : String.format(Locale.ROOT, "10 %% of the value, at least %.0f°", MIN_DEGREES)));
        }
        String desc = String.format(Locale.ROOT, "%s, its first turn event (%s, frames %d-%d, %.2f-%.2f s), the model run"
                + " with %s its turn's forward wave at %.2f s, %.4g frames/s", range, e.kind().name().toLowerCase(Locale.ROOT),
                e.startFrame(), e.endFrame(), e.startS(), e.endS(), Double.isNaN(sc.reversalS()) ? "no reversal and"
                        : String.format(Locale.ROOT, "a reversal at %.2f s and", sc.reversalS()), sc.forwardS(), s.fps());
        return new Target(name, desc, goals, unusable, new Sampling(s.fps(), 0), cf, null, null, sc);
    }

    /** The four turn features of a clip or a run, NaN where it has no turn event or no reversal before it. */
    static Map<Feature, double[]> measure(SkeletonSeries s, ClipFeatures cf) {
        Map<Feature, double[]> m = new EnumMap<>(Feature.class);
        List<TurnEvent> turns = TurnEvents.detect(s);
        TurnEvent e = turns.isEmpty() ? null : turns.get(0);
        MotionEvent back = e == null ? null : TurnSchedule.backwardBefore(cf, e);
        m.put(Feature.TURN_LAG, new double[] {back == null ? Double.NaN : e.startS() - back.endS()});
        m.put(Feature.TURN_DURATION, new double[] {e == null ? Double.NaN : e.durationS()});
        m.put(Feature.TURN_DEPTH, new double[] {e == null ? Double.NaN : e.bendDepthDeg()});
        m.put(Feature.TURN_REORIENTATION, new double[] {e == null ? Double.NaN : Math.abs(e.reorientationDeg())});
        return m;
    }
}
