package org.wormsim.headtag;

import java.util.ArrayList;
import java.util.List;
import org.wormsim.headtag.HeadTracker.Decision;
import org.wormsim.headtag.HeadTracker.Run;
import org.wormsim.skeleton.BodyFrame;

/**
 * Tests each run that proximity linked to the tag only across a long gap ({@link HeadTracker}):
 * a run lasting at least {@value #MIN_RUN_S} s whose {@link MotionCue} says, with confidence
 * ≥ {@value #MIN_CONFIDENCE}, that its first points are the tail is turned round, its frames
 * marked {@link Decision#REORIENTED}. The tagged run is never changed. Worms also crawl backward,
 * which reverses both cues; reversals rarely last {@value #MIN_RUN_S} s, hence the minimum.
 */
public final class RunCheck {
    static final double MIN_RUN_S = 3;
    static final double MIN_CONFIDENCE = 0.3;

    private RunCheck() {
    }

    public static HeadTracker.Result apply(HeadTracker.Result r, double fps) {
        List<BodyFrame> frames = new ArrayList<>(r.frames());
        List<Decision> dec = new ArrayList<>(r.decisions());
        for (Run run : r.runs()) {
            double duration = frames.get(run.to()).timeS() - frames.get(run.from()).timeS();
            if (run.tagged() || duration < MIN_RUN_S) {
                continue;
            }
            MotionCue cue = MotionCue.of(frames.subList(run.from(), run.to() + 1), fps);
            if (cue.score() < 0 && cue.confidence() >= MIN_CONFIDENCE) {
                for (int i = run.from(); i <= run.to(); i++) {
                    BodyFrame f = frames.get(i);
                    if (f.ok()) {
                        frames.set(i, f.with(f.status(), f.pathPx().reversed()));
                        dec.set(i, Decision.REORIENTED);
                    }
                }
            }
        }
        return new HeadTracker.Result(frames, dec, r.runs());
    }
}
