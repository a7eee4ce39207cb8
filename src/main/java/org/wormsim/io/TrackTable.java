package org.wormsim.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;

/**
 * The tracks of a plate clip ({@code NAME.tracks.csv}, docs/FORMATS.md "Track tables"): a magic
 * first line, {@code # key: value} provenance (analyzer version, settings, the input's content),
 * the column line and one row per worm kept, then the tracks left out. Written atomically and last
 * of a plate clip's outputs, so a track table that exists belongs to complete outputs.
 */
public final class TrackTable {
    public static final String MAGIC = "# wormsim tracks v1";
    public static final String SUFFIX = ".tracks.csv";
    static final String COLUMNS = "id,kept,first_frame,last_frame,frames,ok_frames,touching_frames,start,end,file";

    /**
     * One track.
     *
     * @param id the track's id, which is the worm's id in every output (1, 2, … in order of creation)
     * @param kept whether it is in the outputs (else it was left out: too short, or beyond the N longest)
     * @param firstFrame first frame it was placed in
     * @param lastFrame last frame it was placed in
     * @param frames frames it was placed in
     * @param okFrames of those, frames with a centre line
     * @param touchingFrames of those, frames touching another worm
     * @param start how it started (e.g. {@code first_frame}, {@code field_edge}, {@code split_after_touch})
     * @param end how it ended (e.g. {@code clip_end}, {@code lost}), or why it was left out
     * @param file its centre-line file's name, or {@code -}
     */
    public record Row(int id, boolean kept, int firstFrame, int lastFrame, int frames, int okFrames, int touchingFrames,
            String start, String end, String file) {
        public Row {
            if (id < 1 || lastFrame < firstFrame || frames < 0 || okFrames > frames
                    || touchingFrames > frames) {
                throw new IllegalArgumentException("inconsistent track row for track " + id);
            }
            for (String s : List.of(start, end, file)) {
                if (s == null || s.isEmpty() || s.contains(",") || s.contains("\n")) {
                    throw new IllegalArgumentException("track " + id + ": bad text field '" + s + "'");
                }
            }
        }
    }

    private TrackTable() {
    }

    /** Writes {@code rows} under {@code header} (keys and values on one line each), atomically. */
    public static void write(Path file, Map<String, String> header, List<Row> rows) throws IOException {
        StringBuilder b = new StringBuilder(MAGIC).append('\n');
        header.forEach((k, v) -> b.append("# ").append(k).append(": ").append(v.replace('\n', ' ')).append('\n'));
        b.append(COLUMNS).append('\n');
        for (Row r : rows) {
            b.append(r.id()).append(',').append(r.kept() ? "yes" : "no").append(',').append(r.firstFrame()).append(',')
                    .append(r.lastFrame()).append(',').append(r.frames()).append(',').append(r.okFrames()).append(',')
                    .append(r.touchingFrames()).append(',').append(r.start()).append(',').append(r.end()).append(',')
                    .append(r.file()).append('\n');
        }
        AtomicFile.write(file, out -> out.write(b.toString().getBytes(StandardCharsets.UTF_8)));
    }

    /** The header of a track table. */
    public static Map<String, String> readHeader(Path file) {
        return HeaderedText.read(file, MAGIC, "track table", HeaderedText::meta);
    }

    /** The rows of a track table, strictly: every failure names the file and line. */
    public static List<Row> read(Path file) {
        return HeaderedText.read(file, MAGIC, "track table", t -> {
            if (!COLUMNS.equals(t.columns())) {
                throw new InputException(t.at() + "expected the column line '" + COLUMNS + "'");
            }
            List<Row> rows = new ArrayList<>();
            String line;
            while ((line = t.nextLine()) != null) {
                String[] f = line.split(",", -1);
                if (f.length != 10) {
                    throw new InputException(t.at() + "expected 10 fields, got " + f.length);
                }
                try {
                    if (!f[1].equals("yes") && !f[1].equals("no")) {
                        throw new IllegalArgumentException("kept must be yes or no, got '" + f[1] + "'");
                    }
                    rows.add(new Row(Integer.parseInt(f[0]), f[1].equals("yes"), Integer.parseInt(f[2]),
                            Integer.parseInt(f[3]), Integer.parseInt(f[4]), Integer.parseInt(f[5]),
                            Integer.parseInt(f[6]), f[7], f[8], f[9]));
                } catch (IllegalArgumentException e) {
                    throw new InputException(t.at() + e.getMessage());
                }
            }
            return rows;
        });
    }
}
