package org.wormsim.clip;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.IoProblem;
import org.wormsim.base.OutputLock;
import org.wormsim.base.Version;
import org.wormsim.io.CentreLineFile;
import org.wormsim.io.StageLog;
import org.wormsim.io.TrackTable;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.wcon.Wcon;

/**
 * The output files of one analysed clip in its output folder: {@code NAME.body.txt} (the
 * centre-line file), {@code NAME.wcon} (or {@code NAME.wcon.zip}) and, on request, an overlay
 * ({@code NAME.overlay.avi} for videos, {@code NAME.overlay/} of PNGs for image folders).
 *
 * @param input the clip: a video file or an image folder
 * @param outDir the output folder
 * @param overlay whether an overlay is written
 * @param wconZip whether the WCON is zipped
 * @param plate whether the clip is analysed as a plate of several worms: then each worm has its
 *     centre-line file ({@link #wormFile}), the WCON holds them all, and the track table
 *     ({@code NAME.tracks.csv}) is written last and marks the outputs complete
 */
record ClipOutputs(Path input, Path outDir, boolean overlay, boolean wconZip, boolean plate) {
    /** The provenance key of the input's content the outputs were made from. */
    static final String INPUT_CONTENT = "input_content";

    /** Output base name of an input: its file name without extension (a folder's own name). */
    static String baseName(Path input) {
        Path fn = input.toAbsolutePath().normalize().getFileName();
        String n = fn == null ? "input" : fn.toString();
        int dot = n.lastIndexOf('.');
        return !Files.isDirectory(input) && dot > 0 ? n.substring(0, dot) : n;
    }

    String name() {
        return baseName(input);
    }

    Path centreLineFile() {
        return outDir.resolve(name() + CentreLineFile.SUFFIX);
    }

    /**
     * The centre-line file of a plate's worm {@code id}: {@code NAME.wormK.body.txt}, or the clip's
     * own {@code NAME.body.txt} for id 0 (the first worm kept).
     */
    Path wormFile(int id) {
        return id == 0 ? centreLineFile() : outDir.resolve(name() + ".worm" + id + CentreLineFile.SUFFIX);
    }

    /** The track table of a plate clip. */
    Path tracksFile() {
        return outDir.resolve(name() + TrackTable.SUFFIX);
    }

    /** Deletes this clip's worm centre-line files ({@code NAME.body.txt}, {@code NAME.wormK.body.txt}) not named in {@code keep}. */
    void removeWormFilesBut(List<String> keep) throws IOException {
        String prefix = name() + ".worm";
        try (Stream<Path> s = Files.list(outDir)) {
            for (Path p : s.toList()) {
                String f = p.getFileName().toString();
                boolean worm = f.equals(centreLineFile().getFileName().toString()) || f.startsWith(prefix)
                        && f.endsWith(CentreLineFile.SUFFIX) && f.substring(prefix.length(), f.length()
                                - CentreLineFile.SUFFIX.length()).chars().allMatch(Character::isDigit);
                if (worm && !keep.contains(f)) {
                    Files.delete(p);
                }
            }
        }
    }

    Path wcon() {
        return outDir.resolve(Wcon.fileName(name(), wconZip));
    }

    Path overlayPath() {
        return outDir.resolve(name() + (imageFolder() ? ".overlay" : ".overlay.avi"));
    }

    /** Whether the clip is a folder of images (its overlay is a folder of PNGs). */
    boolean imageFolder() {
        return Files.isDirectory(input);
    }

    /**
     * Locks this clip's outputs ({@code .NAME.lock} in the output folder) for one writer: a second
     * analysis of the same clip into the same folder is refused in one line naming the holder, while
     * other clips may be analysed into the folder at the same time.
     */
    OutputLock lock() {
        return OutputLock.acquire("outputs of", outDir.resolve(name()));
    }

    /**
     * Deletes temporary outputs of this clip left by an interrupted earlier run (hidden
     * {@code .NAME.body.txt.*}, {@code .NAME.wcon.*}, {@code .NAME.overlay.*}); the caller holds
     * {@link #lock()}, so none of them belongs to a running writer.
     */
    void removeLeftovers() throws IOException {
        if (!Files.isDirectory(outDir)) {
            return;
        }
        List<String> prefixes = List.of("." + name() + CentreLineFile.SUFFIX + ".", "." + name() + ".wcon.",
                "." + name() + ".overlay.", "." + name() + ".worm", "." + name() + TrackTable.SUFFIX + ".");
        try (Stream<Path> s = Files.list(outDir)) {
            for (Path p : s.filter(p -> prefixes.stream().anyMatch(p.getFileName().toString()::startsWith)).toList()) {
                AtomicFile.deleteTree(p);
            }
        }
    }

    /**
     * True when the clip's centre-line file records {@code settingsJson}, this analyzer's version and
     * the input's present content ({@link #inputContent}), and its WCON (and overlay, if asked for)
     * exist. Modification times play no part: a replaced input is redone whatever its time, a touched
     * one is not.
     */
    boolean upToDate(String settingsJson) throws IOException {
        Path lines = plate ? tracksFile() : centreLineFile();
        if (!Files.isRegularFile(lines) || !Files.exists(wcon()) || (overlay && !Files.exists(overlayPath()))
                || !Files.exists(input)) {
            return false;
        }
        Map<String, String> h = plate ? TrackTable.readHeader(lines) : CentreLineFile.readHeader(lines);
        return settingsJson.equals(h.get("settings")) && ("wormsim " + Version.get()).equals(h.get("analyzer"))
                && inputContent().equals(h.get(INPUT_CONTENT));
    }

    /**
     * The input's content in a few words, as recorded under {@value #INPUT_CONTENT}: a file's size and
     * SHA-256; for an image folder, its file count and the SHA-256 of its files' names, sizes and
     * SHA-256s in name order; then, when the clip has a stage log beside it, the log's size and SHA-256.
     */
    String inputContent() throws IOException {
        IoProblem.requireFileOrFolder(input);
        Path log = stageLogOf(input);
        String withLog = Files.isRegularFile(log) ? "; stage log " + Files.size(log) + " bytes, sha256 " + sha256(log) : "";
        return clipContent() + withLog;
    }

    /** Where clip {@code input}'s stage log would be: {@code NAME.stage.csv} beside it ({@link StageLog}). */
    static Path stageLogOf(Path input) {
        return input.toAbsolutePath().normalize().resolveSibling(baseName(input) + StageLog.SUFFIX);
    }

    private String clipContent() throws IOException {
        if (!Files.isDirectory(input)) {
            return Files.size(input) + " bytes, sha256 " + sha256(input);
        }
        List<Path> files;
        try (Stream<Path> s = Files.list(input)) {
            files = s.filter(Files::isRegularFile).sorted().toList();
        }
        MessageDigest all = digest();
        for (Path f : files) {
            all.update((f.getFileName() + "\t" + Files.size(f) + "\t" + sha256(f) + "\n").getBytes(StandardCharsets.UTF_8));
        }
        return files.size() + " files, sha256 " + HexFormat.of().formatHex(all.digest());
    }

    private static String sha256(Path file) throws IOException {
        MessageDigest d = digest();
        byte[] buf = new byte[1 << 20];
        try (InputStream in = Files.newInputStream(file)) {
            for (int n; (n = in.read(buf)) > 0;) {
                d.update(buf, 0, n);
            }
        }
        return HexFormat.of().formatHex(d.digest());
    }

    private static MessageDigest digest() {
        try {
            return MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }

    /** Writes the clip's centre lines as WCON: in µm when the pixel size is known, else in pixels. */
    void writeWcon(CentreLineRecording rec) throws IOException {
        Wcon.writeFrames(wcon(), rec.hasPixelSize() ? LengthUnit.UM : LengthUnit.PX, rec.fps(), "pixel_path",
                wconProvenance(rec), skeletonFrames(rec), Wcon.Head.UNKNOWN);
    }

    /** Writes a plate's worms as one WCON, record {@code ids[k]} holding {@code recs[k]}'s centre lines. */
    void writePlateWcon(List<CentreLineRecording> recs, List<String> ids) throws IOException {
        List<Wcon.WormFrames> worms = new ArrayList<>();
        for (int k = 0; k < recs.size(); k++) {
            worms.add(new Wcon.WormFrames(ids.get(k), skeletonFrames(recs.get(k)), null));
        }
        Map<String, String> prov = wconProvenance(recs.get(0));
        prov.remove("worm");
        Wcon.writeWorms(wcon(), recs.get(0).hasPixelSize() ? LengthUnit.UM : LengthUnit.PX, recs.get(0).fps(),
                "pixel_path", prov, worms, Wcon.Head.UNKNOWN);
    }

    private static List<SkeletonFrame> skeletonFrames(CentreLineRecording rec) {
        boolean um = rec.hasPixelSize();
        List<SkeletonFrame> sf = new ArrayList<>(rec.frames().size());
        for (CentreLineFrame f : rec.frames()) {
            sf.add(new SkeletonFrame(f.index(), f.timeS(), f.status(),
                    f.hasLine() ? (um ? f.pathPx().scaled(rec.umPerPx()) : f.pathPx()) : null));
        }
        return sf;
    }

    private static Map<String, String> wconProvenance(CentreLineRecording rec) {
        Map<String, String> prov = new LinkedHashMap<>(rec.provenance());
        prov.put("source", rec.source());
        prov.put("units_note", rec.hasPixelSize() ? "um, from um_per_px " + rec.umPerPx() : "pixels: no pixel size was given");
        return prov;
    }
}
