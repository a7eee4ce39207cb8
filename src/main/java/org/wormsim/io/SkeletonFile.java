package org.wormsim.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * Reads and writes skeleton files ({@code *.skeleton.csv}, docs/FORMATS.md): {@code #} header
 * lines with {@code key: value} metadata, then a CSV table {@code frame,t,status,x0,y0,…}, one row
 * per frame, coordinates with 3 decimals, empty where the status is not {@code ok}. One writer and
 * reader serve the simulator and the analyzer.
 */
public final class SkeletonFile {
    /** First line of every skeleton file. */
    public static final String MAGIC = "# wormsim skeleton v1";
    public static final String SUFFIX = ".skeleton.csv";

    private SkeletonFile() {
    }

    public static void write(Path file, SkeletonSeries s) throws IOException {
        AtomicFile.write(file, out -> out.write(format(s).getBytes(StandardCharsets.UTF_8)));
    }

    /** The file's full text. */
    public static String format(SkeletonSeries s) {
        StringBuilder b = new StringBuilder(64 + s.frames().size() * s.points() * 20);
        b.append(MAGIC).append('\n');
        b.append("# unit: ").append(s.unit().token()).append('\n');
        b.append("# points: ").append(s.points()).append('\n');
        b.append("# fps: ").append(s.fps()).append('\n');
        b.append("# segmentation: ").append(s.segmentation()).append('\n');
        for (Map.Entry<String, String> e : s.provenance().entrySet()) {
            b.append("# ").append(e.getKey()).append(": ").append(e.getValue().replace('\n', ' ')).append('\n');
        }
        b.append("frame,t,status");
        for (int i = 0; i < s.points(); i++) {
            b.append(",x").append(i).append(",y").append(i);
        }
        b.append('\n');
        for (SkeletonFrame f : s.frames()) {
            b.append(f.index()).append(',');
            Decimal.append(b, f.timeS(), 6).append(',').append(f.status().token());
            if (f.ok()) {
                Spine sp = f.spine();
                for (int i = 0; i < sp.size(); i++) {
                    b.append(',');
                    Decimal.append(b, sp.x(i), 3).append(',');
                    Decimal.append(b, sp.y(i), 3);
                }
            } else {
                b.append(",".repeat(2 * s.points()));
            }
            b.append('\n');
        }
        return b.toString();
    }

    public static SkeletonSeries read(Path file) {
        return HeaderedText.read(file, MAGIC, "skeleton", t -> {
            Map<String, String> meta = t.meta();
            String line = t.columns();
            int lineNo = t.lineNo();
            LengthUnit unit = LengthUnit.fromToken(t.require("unit"));
            int points = Integer.parseInt(t.require("points"));
            double fps = Double.parseDouble(t.require("fps"));
            String seg = t.require("segmentation");
            meta.keySet().removeAll(List.of("unit", "points", "fps", "segmentation"));
            if (line == null || !line.startsWith("frame,t,status")) {
                throw new InputException(file + ": line " + lineNo + ": missing column header 'frame,t,status,…'");
            }
            List<SkeletonFrame> frames = new ArrayList<>();
            while ((line = t.nextLine()) != null) {
                if (!line.isEmpty()) {
                    frames.add(parseRow(file, t.lineNo(), line, points));
                }
            }
            return new SkeletonSeries(unit, points, fps, seg, meta, frames);
        });
    }

    private static SkeletonFrame parseRow(Path file, int lineNo, String line, int points) {
        String[] c = line.split(",", -1);
        if (c.length != 3 + 2 * points) {
            throw new InputException(file + ": line " + lineNo + ": expected " + (3 + 2 * points)
                    + " columns, got " + c.length);
        }
        try {
            int index = Integer.parseInt(c[0]);
            double t = Double.parseDouble(c[1]);
            FrameStatus st = FrameStatus.fromToken(c[2]);
            if (st != FrameStatus.OK) {
                return new SkeletonFrame(index, t, st, null);
            }
            double[] xy = new double[2 * points];
            for (int i = 0; i < xy.length; i++) {
                xy[i] = Double.parseDouble(c[3 + i]);
            }
            return SkeletonFrame.ok(index, t, Spine.of(xy));
        } catch (IllegalArgumentException e) {
            throw new InputException(file + ": line " + lineNo + ": " + e.getMessage());
        }
    }

}
