package org.wormsim.render;

import java.util.ArrayDeque;
import org.wormsim.model.BodyState;

/**
 * Running figures for the viewer's HUD from successive snapshots: centroid speed over the last
 * {@code windowS} simulated seconds, and the body-wave frequency from the last two upward zero
 * crossings (with hysteresis) of a mid-body joint's D/V bend.
 */
public final class MotionStats {
    /** A crossing counts when the bend goes from below −h to above +h, so jitter near 0 is ignored. */
    static final double HYSTERESIS_RAD = 0.02;

    private record Sample(double t, double x, double y) {
    }

    private final double windowS;
    private final int joint;
    private final ArrayDeque<Sample> samples = new ArrayDeque<>();
    private boolean armed;
    private double lastCrossing = Double.NaN;
    private double frequencyHz = Double.NaN;

    /**
     * @param windowS averaging window for the speed, simulated s
     * @param joint the joint (0-based) whose bend times the wave
     */
    public MotionStats(double windowS, int joint) {
        this.windowS = windowS;
        this.joint = joint;
    }

    /** Adds a snapshot; snapshots with a time not after the last one are ignored. */
    public void add(BodyState s) {
        if (!samples.isEmpty() && s.timeS() <= samples.peekLast().t()) {
            return;
        }
        int m = s.segmentCount() + 1;
        double cx = 0;
        double cy = 0;
        for (int i = 0; i < m; i++) {
            cx += s.point(i, 0) / m;
            cy += s.point(i, 1) / m;
        }
        samples.addLast(new Sample(s.timeS(), cx, cy));
        while (samples.size() > 2 && samples.peekFirst().t() < s.timeS() - windowS) {
            samples.removeFirst();
        }
        double a = s.dvAngle(joint);
        if (a < -HYSTERESIS_RAD) {
            armed = true;
        } else if (armed && a > HYSTERESIS_RAD) {
            armed = false;
            if (!Double.isNaN(lastCrossing) && s.timeS() > lastCrossing) {
                frequencyHz = 1 / (s.timeS() - lastCrossing);
            }
            lastCrossing = s.timeS();
        }
    }

    /** Centroid speed over the window, µm/s; NaN before two snapshots. */
    public double speedUmPerS() {
        if (samples.size() < 2) {
            return Double.NaN;
        }
        Sample a = samples.peekFirst();
        Sample b = samples.peekLast();
        return Math.hypot(b.x() - a.x(), b.y() - a.y()) / (b.t() - a.t());
    }

    /** Body-wave frequency, Hz; NaN until two upward crossings were seen. */
    public double frequencyHz() {
        return frequencyHz;
    }

    /** Centroid of the latest snapshot, µm (x, y); NaN before any. */
    public double[] centroid() {
        if (samples.isEmpty()) {
            return new double[] {Double.NaN, Double.NaN};
        }
        return new double[] {samples.peekLast().x(), samples.peekLast().y()};
    }
}
