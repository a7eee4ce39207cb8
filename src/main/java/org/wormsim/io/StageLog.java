package org.wormsim.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.base.InputException;
import org.wormsim.base.TextLines;

/**
 * A tracking rig's log of where its stage was, read strictly: a header {@code frame,x_px,y_px},
 * {@code frame,x_um,y_um}, {@code t_s,x_px,y_px} or {@code t_s,x_um,y_um}, then one row per logged
 * frame or time, increasing (not every frame need be logged). x, y is the plate position of the
 * image's pixel (0, 0), so that plate = image + stage, as the analyzer's own stage motion has it;
 * a log whose axes run the other way needs its columns negated. Micrometres are turned into pixels
 * with the clip's pixel size. Between logged rows the position is interpolated linearly; a frame
 * outside the logged range is refused. Every refusal is an {@link InputException} naming the file,
 * the line and the column. Immutable.
 */
public final class StageLog {
    /** A clip's stage log is found beside it under this suffix: {@code CLIP_STEM.stage.csv}. */
    public static final String SUFFIX = ".stage.csv";

    private final Path file;
    private final boolean byFrame;
    private final double[] keys;
    private final double[] xPx;
    private final double[] yPx;

    private StageLog(Path file, boolean byFrame, double[] keys, double[] xPx, double[] yPx) {
        this.file = file;
        this.byFrame = byFrame;
        this.keys = keys;
        this.xPx = xPx;
        this.yPx = yPx;
    }

    public Path file() {
        return file;
    }

    /** Number of logged rows. */
    public int rows() {
        return keys.length;
    }

    /** Whether rows are keyed by frame number (else by time). */
    public boolean byFrame() {
        return byFrame;
    }

    /**
     * The stage position {x, y} (px) of frame {@code frame} at {@code timeS}.
     *
     * @throws InputException naming the file when the frame lies outside the logged range
     */
    public double[] at(int frame, double timeS) {
        double k = byFrame ? frame : timeS;
        if (k < keys[0] - 1e-9 || k > keys[keys.length - 1] + 1e-9) {
            throw new InputException(file + ": the stage log covers " + (byFrame ? "frames " : "times ") + show(keys[0])
                    + " to " + show(keys[keys.length - 1]) + (byFrame ? "" : " s") + "; frame " + frame + " (" + show(timeS)
                    + " s) lies outside it");
        }
        int i = 0;
        while (i + 1 < keys.length && keys[i + 1] < k) {
            i++;
        }
        if (i + 1 == keys.length || keys[i] >= k) {
            return new double[] {xPx[i], yPx[i]};
        }
        double w = (k - keys[i]) / (keys[i + 1] - keys[i]);
        return new double[] {xPx[i] + w * (xPx[i + 1] - xPx[i]), yPx[i] + w * (yPx[i + 1] - yPx[i])};
    }

    private static String show(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }

    /**
     * Reads {@code file}.
     *
     * @param umPerPx the clip's pixel size, µm, or NaN when unknown (then a log in µm is refused)
     */
    public static StageLog read(Path file, double umPerPx) {
        try (TextLines t = TextLines.open(file)) {
            String header = t.next();
            if (header == null) {
                throw new InputException(file + ": line 1: the stage log is empty; expected a header such as frame,x_px,y_px");
            }
            String[] h = header.trim().split(",", -1);
            boolean byFrame = h.length == 3 && h[0].trim().equals("frame");
            boolean byTime = h.length == 3 && h[0].trim().equals("t_s");
            String unit = h.length == 3 && h[1].trim().startsWith("x_") ? h[1].trim().substring(2) : "";
            if (!(byFrame || byTime) || !(unit.equals("px") || unit.equals("um")) || !h[2].trim().equals("y_" + unit)) {
                throw new InputException(file + ": line " + t.lineNo() + ": expected the header frame,x_px,y_px,"
                        + " frame,x_um,y_um, t_s,x_px,y_px or t_s,x_um,y_um, got '" + TextLines.printable(header) + "'");
            }
            double scale = 1;
            if (unit.equals("um")) {
                if (!(umPerPx > 0)) {
                    throw new InputException(file + ": a stage log in µm needs the clip's pixel size (--um-per-px)");
                }
                scale = 1 / umPerPx;
            }
            List<double[]> rows = new ArrayList<>();
            String line;
            while ((line = t.next()) != null) {
                if (line.isBlank()) {
                    continue;
                }
                String[] c = line.split(",", -1);
                String at = file + ": line " + t.lineNo() + ", column ";
                if (c.length != 3) {
                    throw new InputException(at + Math.min(c.length + 1, 4) + ": the row has " + c.length
                            + " columns, the header 3");
                }
                double[] r = new double[3];
                for (int i = 0; i < 3; i++) {
                    try {
                        r[i] = Decimal.parse(c[i].trim());
                    } catch (IllegalArgumentException e) {
                        throw new InputException(at + (i + 1) + " (" + h[i].trim() + "): " + e.getMessage());
                    }
                }
                if (byFrame && (r[0] != Math.rint(r[0]) || r[0] < 0)) {
                    throw new InputException(at + "1 (frame): " + c[0].trim() + " is not a frame number");
                }
                if (!rows.isEmpty() && !(r[0] > rows.get(rows.size() - 1)[0])) {
                    throw new InputException(at + "1 (" + h[0].trim() + "): " + c[0].trim() + " does not increase");
                }
                rows.add(new double[] {r[0], r[1] * scale, r[2] * scale});
            }
            if (rows.isEmpty()) {
                throw new InputException(file + ": line " + (t.lineNo() + 1) + ": no rows after the header");
            }
            return new StageLog(file, byFrame, rows.stream().mapToDouble(r -> r[0]).toArray(),
                    rows.stream().mapToDouble(r -> r[1]).toArray(), rows.stream().mapToDouble(r -> r[2]).toArray());
        } catch (IOException e) {
            throw new InputException(file + ": cannot read: " + TextLines.printable(String.valueOf(e.getMessage())));
        }
    }
}
