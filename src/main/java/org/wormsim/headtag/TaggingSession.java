package org.wormsim.headtag;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.stream.Stream;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;
import org.wormsim.base.Json;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.HeadTag;

/**
 * The head-tagging tool's state, without any display: the centre-line files of one folder, which one is
 * shown, which are tagged or skipped, and an undo history. Every tag is written into its centre-line file
 * at once and atomically ({@link CentreLineFile#write}); the shown clip and the skipped ones are kept in
 * {@value #STATE_FILE} in the folder, so closing and reopening resumes where the user was (or, the
 * first time, at the first untagged clip). Tagging or skipping moves on to the next clip.
 */
public final class TaggingSession {
    public static final String STATE_FILE = ".wormsim-tagging.json";

    /** What a clip looks like in the tool. */
    public enum ClipState {
        UNTAGGED, TAGGED_MANUAL, TAGGED_AUTO, SKIPPED
    }

    /** One clip: its centre-line file, its content, and the frame shown (first with a centre line, or null). */
    public record Clip(Path file, CentreLineRecording recording, CentreLineFrame shown) {
        public String name() {
            return file.getFileName().toString();
        }
    }

    /** An undoable change: the clip's tag before it, and whether it was skipped before. */
    private record Change(int clip, HeadTag tagBefore, boolean skippedBefore) {
    }

    private final Path folder;
    private final List<Clip> clips = new ArrayList<>();
    private final Set<String> skipped = new LinkedHashSet<>();
    private final Deque<Change> undo = new ArrayDeque<>();
    private int current;

    private TaggingSession(Path folder) {
        this.folder = folder;
    }

    /** Opens the centre-line files of {@code folder}; throws {@link InputException} when there are none. */
    public static TaggingSession open(Path folder) {
        return open(folder, r -> true);
    }

    /**
     * Opens the centre-line files of {@code folder} that {@code include} accepts (e.g.
     * {@link AutoHead#needsPerson}), or all of them when it accepts none; throws
     * {@link InputException} when there are none.
     */
    public static TaggingSession open(Path folder, java.util.function.Predicate<CentreLineRecording> include) {
        TaggingSession s = new TaggingSession(folder);
        try (Stream<Path> files = Files.list(folder)) {
            List<Clip> all = new ArrayList<>();
            for (Path f : files.filter(p -> p.getFileName().toString().endsWith(CentreLineFile.SUFFIX)).sorted().toList()) {
                CentreLineRecording r = CentreLineFile.read(f);
                all.add(new Clip(f, r, ManualHead.firstWithPath(r)));
            }
            all.stream().filter(c -> include.test(c.recording())).forEach(s.clips::add);
            if (s.clips.isEmpty()) {
                s.clips.addAll(all);
            }
        } catch (IOException e) {
            throw new InputException(folder + ": cannot list folder: " + e.getMessage());
        }
        if (s.clips.isEmpty()) {
            throw new InputException(folder + ": no centre-line files (*" + CentreLineFile.SUFFIX + "); make them with 'wormsim analyze'");
        }
        s.current = s.resume();
        return s;
    }

    private int resume() {
        Path state = folder.resolve(STATE_FILE);
        String at = null;
        if (Files.exists(state)) {
            try {
                JsonNode n = Json.mapper().readTree(state.toFile());
                n.path("skipped").forEach(v -> skipped.add(v.asText()));
                at = n.path("current").asText(null);
            } catch (IOException e) {
                at = null;
            }
        }
        for (int i = 0; i < clips.size(); i++) {
            if (clips.get(i).name().equals(at)) {
                return i;
            }
        }
        for (int i = 0; i < clips.size(); i++) {
            if (state(i) == ClipState.UNTAGGED) {
                return i;
            }
        }
        return 0;
    }

    public int size() {
        return clips.size();
    }

    public int currentIndex() {
        return current;
    }

    public Clip current() {
        return clips.get(current);
    }

    public Clip clip(int i) {
        return clips.get(i);
    }

    public ClipState state(int i) {
        HeadTag t = clips.get(i).recording().headTag();
        if (t != null) {
            return t.source() == HeadTag.Source.MANUAL ? ClipState.TAGGED_MANUAL : ClipState.TAGGED_AUTO;
        }
        return skipped.contains(clips.get(i).name()) ? ClipState.SKIPPED : ClipState.UNTAGGED;
    }

    public long taggedCount() {
        return java.util.stream.IntStream.range(0, size()).filter(i -> clips.get(i).recording().headTag() != null).count();
    }

    /** E.g. "3 of 7 clips tagged, 1 skipped — clip 4 of 7: a.body.txt (untagged)". */
    public String status() {
        long skip = java.util.stream.IntStream.range(0, size()).filter(i -> state(i) == ClipState.SKIPPED).count();
        return String.format(Locale.ROOT, "%d of %d clips tagged, %d skipped — clip %d of %d: %s (%s)", taggedCount(),
                size(), skip, current + 1, size(), current().name(),
                state(current).name().toLowerCase(Locale.ROOT).replace('_', ' '));
    }

    /** Tags the shown clip at the end nearest (x, y) (full-frame px) and moves on. */
    public HeadTag clickAt(double x, double y) throws IOException {
        Clip c = current();
        HeadTag tag = ManualHead.at(c.shown(), x, y);
        set(current, tag);
        advance();
        return tag;
    }

    /** Tags the shown clip at end {@code end} (0: the path's first point, 1: its last) and moves on. */
    public HeadTag chooseEnd(int end) throws IOException {
        Clip c = current();
        if (c.shown() == null) {
            throw new IllegalArgumentException("this clip has no frame with a centre line");
        }
        var p = c.shown().pathPx();
        int k = end == 0 ? 0 : p.size() - 1;
        return clickAt(p.x(k), p.y(k));
    }

    /** Leaves the shown clip untagged, remembered as skipped, and moves on. */
    public void skip() throws IOException {
        undo.push(new Change(current, current().recording().headTag(), skipped.contains(current().name())));
        skipped.add(current().name());
        saveState();
        advance();
    }

    public void next() throws IOException {
        current = Math.min(size() - 1, current + 1);
        saveState();
    }

    public void previous() throws IOException {
        current = Math.max(0, current - 1);
        saveState();
    }

    public boolean canUndo() {
        return !undo.isEmpty();
    }

    /** Reverts the last tag or skip (rewriting the centre-line file) and shows that clip again. */
    public boolean undo() throws IOException {
        Change ch = undo.poll();
        if (ch == null) {
            return false;
        }
        Clip c = clips.get(ch.clip());
        if (!java.util.Objects.equals(c.recording().headTag(), ch.tagBefore())) {
            write(ch.clip(), ch.tagBefore());
        }
        if (ch.skippedBefore()) {
            skipped.add(c.name());
        } else {
            skipped.remove(c.name());
        }
        current = ch.clip();
        saveState();
        return true;
    }

    private void set(int i, HeadTag tag) throws IOException {
        Clip c = clips.get(i);
        undo.push(new Change(i, c.recording().headTag(), skipped.contains(c.name())));
        write(i, tag);
        skipped.remove(c.name());
    }

    private void write(int i, HeadTag tag) throws IOException {
        Clip c = clips.get(i);
        CentreLineRecording r = c.recording().withHeadTag(tag);
        CentreLineFile.write(c.file(), r);
        clips.set(i, new Clip(c.file(), r, c.shown()));
    }

    /** To the next clip that is neither tagged nor skipped, else just the next one. */
    private void advance() throws IOException {
        for (int k = 1; k <= size(); k++) {
            int i = (current + k) % size();
            if (state(i) == ClipState.UNTAGGED) {
                current = i;
                saveState();
                return;
            }
        }
        current = Math.min(size() - 1, current + 1);
        saveState();
    }

    private void saveState() throws IOException {
        ObjectNode n = Json.mapper().createObjectNode();
        n.put("current", current().name());
        var arr = n.putArray("skipped");
        skipped.forEach(arr::add);
        AtomicFile.writeJson(folder.resolve(STATE_FILE), n);
    }
}
