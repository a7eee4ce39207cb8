package org.wormsim.track;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.wormsim.base.Box;

/**
 * A touching group: tracks seen as one detection (two or more, or one on a detection large enough
 * for two: touching a worm no track follows), followed as one blob by its own
 * constant-velocity model (velocity smoothed exponentially, weight {@value TrackState#VELOCITY_SMOOTHING})
 * and its merged area, while each member's own state stays frozen at its last ALONE frame.
 */
final class Group implements Target {
    private final List<TrackState> members = new ArrayList<>();
    private Box box;
    private double xPx;
    private double yPx;
    private double vxPxPerFrame;
    private double vyPxPerFrame;
    private int areaPx;
    private int lastFrame;

    /** A group on {@code d} in {@code frame}; its blob starts with the mean of the members' velocities. */
    Group(List<TrackState> members, int frame, Detection d) {
        for (TrackState t : members) {
            vxPxPerFrame += t.vxPxPerFrame() / members.size();
            vyPxPerFrame += t.vyPxPerFrame() / members.size();
        }
        add(members);
        set(frame, d);
    }

    /** The members, by id. */
    List<TrackState> members() {
        return List.copyOf(members);
    }

    /** Adds members (kept in id order). */
    void add(List<TrackState> more) {
        for (TrackState t : more) {
            if (!members.contains(t)) {
                members.add(t);
            }
        }
        members.sort(Comparator.comparingInt(TrackState::id));
    }

    /** Drops the members that have ended or left the group. */
    void prune() {
        members.removeIf(t -> !t.open() || t.group() != this);
    }

    int minId() {
        return members.get(0).id();
    }

    @Override
    public Box box() {
        return box;
    }

    /** The blob was seen as {@code d} in {@code frame}. */
    void place(int frame, Detection d) {
        int dt = frame - lastFrame;
        vxPxPerFrame = TrackState.VELOCITY_SMOOTHING * (d.xPx() - xPx) / dt
                + (1 - TrackState.VELOCITY_SMOOTHING) * vxPxPerFrame;
        vyPxPerFrame = TrackState.VELOCITY_SMOOTHING * (d.yPx() - yPx) / dt
                + (1 - TrackState.VELOCITY_SMOOTHING) * vyPxPerFrame;
        set(frame, d);
    }

    @Override
    public int lastFrame() {
        return lastFrame;
    }

    @Override
    public int coastFrames(int frame) {
        return Math.max(1, Math.min(TrackState.MAX_COAST_FRAMES, frame - lastFrame));
    }

    @Override
    public double xPx() {
        return xPx;
    }

    @Override
    public double yPx() {
        return yPx;
    }

    @Override
    public double vxPxPerFrame() {
        return vxPxPerFrame;
    }

    @Override
    public double vyPxPerFrame() {
        return vyPxPerFrame;
    }

    @Override
    public double expectedAreaPx() {
        return areaPx;
    }

    private void set(int frame, Detection d) {
        box = d.box();
        xPx = d.xPx();
        yPx = d.yPx();
        areaPx = d.areaPx();
        lastFrame = frame;
    }
}
