package org.wormsim.io;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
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
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String first = r.readLine();
            if (!MAGIC.equals(first)) {
                throw new InputException(file + ": not a wormsim skeleton file (first line must be '" + MAGIC + "')");
            }
            Map<String, String> meta = new LinkedHashMap<>();
            String line;
            int lineNo = 1;
            while ((line = r.readLine()) != null && line.startsWith("#")) {
                lineNo++;
                int c = line.indexOf(':');
                if (c < 0) {
                    throw new InputException(file + ": line " + lineNo + ": header line without 'key: value'");
                }
                meta.put(line.substring(1, c).trim(), line.substring(c + 1).trim());
            }
            lineNo++;
            LengthUnit unit = LengthUnit.fromToken(require(file, meta, "unit"));
            int points = Integer.parseInt(require(file, meta, "points"));
            double fps = Double.parseDouble(require(file, meta, "fps"));
            String seg = require(file, meta, "segmentation");
            meta.keySet().removeAll(List.of("unit", "points", "fps", "segmentation"));
            if (line == null || !line.startsWith("frame,t,status")) {
                throw new InputException(file + ": line " + lineNo + ": missing column header 'frame,t,status,…'");
            }
            List<SkeletonFrame> frames = new ArrayList<>();
            while ((line = r.readLine()) != null) {
                lineNo++;
                if (line.isEmpty()) {
                    continue;
                }
                frames.add(parseRow(file, lineNo, line, points));
            }
            return new SkeletonSeries(unit, points, fps, seg, meta, frames);
        } catch (NoSuchFileException e) {
            throw new InputException(file + ": no such file");
        } catch (IOException e) {
            throw new InputException(file + ": cannot read: " + e.getMessage());
        } catch (IllegalArgumentException e) {
            throw new InputException(file + ": " + e.getMessage());
        }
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

    private static String require(Path file, Map<String, String> meta, String key) {
        String v = meta.get(key);
        if (v == null) {
            throw new InputException(file + ": header lacks '# " + key + ": …'");
        }
        return v;
    }
}
