package org.wormsim.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.wormsim.base.FrameRange;
import org.wormsim.base.InputException;
import org.wormsim.base.TextLines;

/**
 * A measured worm's posture over time, as a kymogram CSV holds it: a header
 * {@code frame,joint01,…,jointNN} and one row per frame, the frame number then the turning angle of
 * each of N joints, head first, in radians, on a body cut into N + 1 equal segments (what trackers
 * such as ElegansBot write). Read strictly ({@link TextLines}: UTF-8, line by line): every value a
 * finite number, angles within ±π, frames counting up by one (each row is one clip frame), every
 * row as many columns as the header; blank lines are skipped. Each refusal is an
 * {@link InputException} naming the file, the line and the column. Immutable.
 */
public final class Kymogram {
    /** Most joints a row may have. */
    public static final int MAX_JOINTS = 1000;

    private final Path file;
    private final int firstFrame;
    private final List<double[]> anglesRad;

    /**
     * @param file where it was read from
     * @param firstFrame the frame number of row 0
     * @param anglesRad per frame, its N joint angles, head first, rad (copied)
     */
    Kymogram(Path file, int firstFrame, List<double[]> anglesRad) {
        if (anglesRad.isEmpty()) {
            throw new IllegalArgumentException("a kymogram needs a frame");
        }
        this.file = file;
        this.firstFrame = firstFrame;
        this.anglesRad = anglesRad.stream().map(double[]::clone).toList();
    }

    /** Where it was read from. */
    public Path file() {
        return file;
    }

    /** The frame number of row 0. */
    public int firstFrame() {
        return firstFrame;
    }

    /** Number of joints N. */
    public int jointCount() {
        return anglesRad.get(0).length;
    }

    /** Number of frames. */
    public int frameCount() {
        return anglesRad.size();
    }

    /** The joint angles of row {@code k} (frame {@code firstFrame + k}), rad: a copy. */
    public double[] angles(int k) {
        return anglesRad.get(k).clone();
    }

    /**
     * The frames {@code range} names (by frame number, inclusive).
     *
     * @throws InputException naming {@code option} when the range holds fewer than 2 of the file's frames
     */
    public Kymogram select(FrameRange range, String option) {
        int last = firstFrame + frameCount() - 1;
        int from = Math.max(range.from(), firstFrame);
        int to = range.toEnd() ? last : Math.min(range.to(), last);
        if (to - from < 1) {
            throw new InputException(option + " " + range + ": " + file + " has frames " + firstFrame + " to " + last
                    + "; choose at least 2 of them");
        }
        return new Kymogram(file, from, anglesRad.subList(from - firstFrame, to - firstFrame + 1));
    }

    /** Reads {@code file}; see the class comment for what is refused. */
    public static Kymogram read(Path file, int maxFrames) {
        try (TextLines t = TextLines.open(file)) {
            String header = t.next();
            while (header != null && header.isBlank()) {
                header = t.next();
            }
            if (header == null) {
                throw new InputException(file + ": line 1, column 1: the file is empty; expected the header"
                        + " 'frame,joint01,…,jointNN' and one row per frame");
            }
            int joints = checkHeader(file, t.lineNo(), header.split(",", -1));
            List<double[]> rows = new ArrayList<>();
            int first = 0;
            String line;
            while ((line = t.next()) != null) {
                if (line.isBlank()) {
                    continue;
                }
                String[] c = line.split(",", -1);
                String at = file + ": line " + t.lineNo() + ", column ";
                if (c.length != joints + 1) {
                    int col = Math.min(c.length, joints + 1) + 1;
                    throw new InputException(at + col + (c.length < joints + 1 ? " (" + name(col) + "): missing" : ": extra")
                            + "; the row has " + c.length + " columns, the header " + (joints + 1));
                }
                int frame = parseFrame(at, c[0]);
                if (rows.isEmpty()) {
                    first = frame;
                } else if (frame != first + rows.size()) {
                    throw new InputException(at + "1 (frame): frame " + frame + " after frame " + (first + rows.size() - 1)
                            + " (frames count up by one: each row is one clip frame)");
                }
                if (rows.size() == maxFrames) {
                    throw new InputException(at + "1 (frame): more than " + maxFrames + " frames, the most a clip may have");
                }
                double[] a = new double[joints];
                for (int j = 0; j < joints; j++) {
                    a[j] = parseAngle(at + (j + 2) + " (" + name(j + 2) + "): ", c[j + 1]);
                }
                rows.add(a);
            }
            if (rows.isEmpty()) {
                throw new InputException(file + ": line " + (t.lineNo() + 1) + ", column 1: no frames after the header");
            }
            return new Kymogram(file, first, rows);
        } catch (IOException e) {
            throw new InputException(file + ": cannot read: " + TextLines.printable(String.valueOf(e.getMessage())));
        }
    }

    private static int checkHeader(Path file, int lineNo, String[] c) {
        String at = file + ": line " + lineNo + ", column ";
        if (c.length < 3 || c.length > MAX_JOINTS + 1) {
            throw new InputException(at + Math.min(c.length + 1, MAX_JOINTS + 2) + ": the header names " + (c.length - 1)
                    + (c.length == 2 ? " joint" : " joints") + "; expected 'frame,joint01,…,jointNN' with 2 to " + MAX_JOINTS + " joints");
        }
        for (int i = 0; i < c.length; i++) {
            if (!c[i].trim().equals(name(i + 1))) {
                throw new InputException(at + (i + 1) + ": expected '" + name(i + 1) + "' in the header, got '"
                        + TextLines.printable(c[i]) + "'");
            }
        }
        return c.length - 1;
    }

    /** The header's name of column {@code col} (1-based): frame, joint01, joint02, … */
    private static String name(int col) {
        return col == 1 ? "frame" : String.format(Locale.ROOT, "joint%02d", col - 1);
    }

    private static int parseFrame(String at, String text) {
        try {
            int f = Decimal.parseInt(text.trim(), "frame");
            if (f < 0) {
                throw new IllegalArgumentException("frame " + f + " is negative");
            }
            return f;
        } catch (IllegalArgumentException e) {
            throw new InputException(at + "1 (frame): " + e.getMessage());
        }
    }

    private static double parseAngle(String at, String text) {
        double a;
        try {
            a = Decimal.parse(text.trim());
        } catch (IllegalArgumentException e) {
            throw new InputException(at + e.getMessage() + " (a joint angle in radians)");
        }
        if (Math.abs(a) > Math.PI) {
            throw new InputException(at + "angle " + text.trim() + " rad is beyond ±π");
        }
        return a;
    }
}
