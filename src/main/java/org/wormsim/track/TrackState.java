package org.wormsim.track;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Deque;
import org.wormsim.base.Box;

/**
 * One open track's state: its last ALONE box, centroid and velocity (a constant-velocity model,
 * the velocity smoothed exponentially with weight {@value #VELOCITY_SMOOTHING} on the newest step),
 * its typical area (the median of the areas of its last {@value #AREA_HISTORY} ALONE frames off the
 * field's edge, where a worm is seen whole), and
 * the bookkeeping the finished {@link Track} is made of. While the worm is in a touching group its
 * own position and velocity stay frozen at its last ALONE frame.
 */
final class TrackState implements Target {
    static final double VELOCITY_SMOOTHING = 0.5;
    static final int AREA_HISTORY = 15;
    /** A prediction extrapolates the velocity over at most this many frames. */
    static final int MAX_COAST_FRAMES = 10;

    private final int id;
    private final int firstFrame;
    private final TrackStart start;
    private int lastFrame;
    private boolean lastAtEdge;
    private int touchingEpisodes;
    private TrackEnd end;
    private Group group;

    private Box box;
    private double xPx;
    private double yPx;
    private double vxPxPerFrame;
    private double vyPxPerFrame;
    private boolean moved;
    private int aloneFrame;
    private final Deque<Integer> areasPx = new ArrayDeque<>();
    private final Deque<Integer> edgeAreasPx = new ArrayDeque<>();
    private double largestTypicalPx;

    TrackState(int id, int frame, TrackStart start, Detection d) {
        this.id = id;
        this.firstFrame = frame;
        this.start = start;
        setAlone(frame, d);
    }

    int id() {
        return id;
    }

    boolean open() {
        return end == null;
    }

    Group group() {
        return group;
    }

    void setGroup(Group g) {
        group = g;
    }

    boolean lastAtEdge() {
        return lastAtEdge;
    }

    @Override
    public int lastFrame() {
        return lastFrame;
    }

    int aloneFrame() {
        return aloneFrame;
    }

    @Override
    public Box box() {
        return box;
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

    /** The median area of its recent ALONE frames off the field's edge (of those at the edge while there are none), px. */
    double typicalAreaPx() {
        int[] a = (areasPx.isEmpty() ? edgeAreasPx : areasPx).stream().mapToInt(Integer::intValue).sorted().toArray();
        return a.length % 2 == 1 ? a[a.length / 2] : 0.5 * (a[a.length / 2 - 1] + a[a.length / 2]);
    }

    /**
     * The largest typical area it has had off the field's edge over a full history of {@value
     * #AREA_HISTORY} frames, or its typical area now when that is larger (so too before the history
     * is full), px: a worm does not grow by half within a clip, but its typical area shrinks for a
     * while in a coil (the body hides itself) or when its region falls apart (across a light core),
     * and against that a whole worm afterwards would look like two.
     */
    double wholeAreaPx() {
        return Math.max(largestTypicalPx, typicalAreaPx());
    }

    /** Whether it has been seen whole (ALONE off the field's edge), so that its typical area is its own. */
    boolean seenWhole() {
        return !areasPx.isEmpty();
    }

    @Override
    public double expectedAreaPx() {
        return typicalAreaPx();
    }

    /** Frames since its last ALONE frame, at least 1, at most {@value #MAX_COAST_FRAMES}. */
    @Override
    public int coastFrames(int frame) {
        return Math.max(1, Math.min(MAX_COAST_FRAMES, frame - aloneFrame));
    }

    /** Placed ALONE on {@code d}: the velocity is updated from the step since its last ALONE frame. */
    void placeAlone(int frame, Detection d) {
        int dt = frame - aloneFrame;
        double vx = (d.xPx() - xPx) / dt;
        double vy = (d.yPx() - yPx) / dt;
        double w = moved ? VELOCITY_SMOOTHING : 1;
        vxPxPerFrame = w * vx + (1 - w) * vxPxPerFrame;
        vyPxPerFrame = w * vy + (1 - w) * vyPxPerFrame;
        moved = true;
        setAlone(frame, d);
    }

    /** Placed ALONE on {@code d} after parting from a touching group: it keeps its pre-touch velocity. */
    void placeAloneAfterTouch(int frame, Detection d) {
        setAlone(frame, d);
    }

    /** Placed TOUCHING on {@code d}: its own position and velocity stay as they were. */
    void placeTouching(int frame, Detection d) {
        lastFrame = frame;
        lastAtEdge = d.atEdge();
    }

    void countTouchingEpisode() {
        touchingEpisodes++;
    }

    void end(TrackEnd how) {
        end = how;
        group = null;
    }

    /** The finished track; it must have ended. */
    Track track() {
        return new Track(id, firstFrame, lastFrame, start, end, touchingEpisodes);
    }

    private void setAlone(int frame, Detection d) {
        box = d.box();
        xPx = d.xPx();
        yPx = d.yPx();
        aloneFrame = frame;
        lastFrame = frame;
        lastAtEdge = d.atEdge();
        Deque<Integer> areas = d.atEdge() ? edgeAreasPx : areasPx;
        areas.addLast(d.areaPx());
        if (areas.size() > AREA_HISTORY) {
            areas.removeFirst();
        }
        if (!d.atEdge() && areasPx.size() == AREA_HISTORY) {
            largestTypicalPx = Math.max(largestTypicalPx, typicalAreaPx());
        }
    }

    @Override
    public String toString() {
        return "track " + id + " at " + Arrays.toString(new double[] {xPx, yPx});
    }
}
