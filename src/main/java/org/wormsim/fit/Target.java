package org.wormsim.fit;

import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import org.wormsim.model.MediumChoice;

/**
 * One thing the model is fitted to: a filmed or simulated worm, a features summary, or published
 * values. It says which features it offers ({@link #goals}), which it cannot offer and why
 * ({@link #unusable}), and how its skeletons were sampled.
 *
 * @param name short name (file stem or the literature file's name)
 * @param description what was read, e.g. "frames 0:180, 181 with a skeleton, px, plate frame"
 * @param goals the usable features
 * @param unusable the features it cannot offer, with the reason
 * @param sampling how to record the simulated worm for comparison with it
 * @param clip the target's own features when it is a clip (for reports), else null
 * @param replay the postures and real path a {@code --motion path} target is replayed with, else null
 * @param medium the medium the target was measured in, where the model is run to be compared with
 *     it (a literature value's {@code "medium"}); null: the model's own medium
 * @param turn for a {@code --motion turn} target, when the model reverses and turns and how long it
 *     runs ({@link TurnTargets}); else null
 */
public record Target(String name, String description, Map<Feature, Goal> goals, Map<Feature, String> unusable,
        Sampling sampling, org.wormsim.features.ClipFeatures clip,
        org.wormsim.replay.ReplayInput replay, MediumChoice medium, TurnSchedule turn) {
    /** A target compared with the model in its own medium. */
    public Target(String name, String description, Map<Feature, Goal> goals, Map<Feature, String> unusable,
            Sampling sampling, org.wormsim.features.ClipFeatures clip, org.wormsim.replay.ReplayInput replay) {
        this(name, description, goals, unusable, sampling, clip, replay, null, null);
    }

    /** A target compared with the model in {@code medium}. */
    public Target(String name, String description, Map<Feature, Goal> goals, Map<Feature, String> unusable,
            Sampling sampling, org.wormsim.features.ClipFeatures clip, org.wormsim.replay.ReplayInput replay,
            MediumChoice medium) {
        this(name, description, goals, unusable, sampling, clip, replay, medium, null);
    }

    public Target {
        EnumMap<Feature, Goal> g = new EnumMap<>(Feature.class);
        g.putAll(goals);
        goals = Collections.unmodifiableMap(g);
        unusable = Collections.unmodifiableMap(new LinkedHashMap<>(unusable));
    }
}
