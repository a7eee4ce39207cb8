package org.wormsim.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.wormsim.base.InputException;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.wcon.WconReader;

/**
 * Loads skeleton and WCON inputs as clips, one input at a time, for one command run: a skeleton
 * file is one clip; a WCON file gives one clip per worm id (only the ids asked for, when some
 * are), named after the input, followed by {@code -<id>} when the file holds several worms. A
 * file that an earlier WCON input already read as one of its chunks gives no clip. Clip names are
 * unique within the run.
 */
public final class ClipLoader {
    /**
     * One worm of one input.
     *
     * @param name the name its outputs are written under
     * @param file the input file
     * @param wormId its WCON id, or null for a skeleton file
     * @param series its frames
     */
    public record Clip(String name, Path file, String wormId, SkeletonSeries series) {
    }

    private final Set<String> ids;
    private final Set<String> taken = new HashSet<>();
    private final Set<Path> read = new HashSet<>();

    /** @param ids the worm ids to take from WCON inputs; empty for all */
    public ClipLoader(Collection<String> ids) {
        this.ids = new LinkedHashSet<>(ids);
    }

    /**
     * The clips of {@code in}; empty when it was read as a chunk of an earlier input.
     *
     * @throws InputException for a file that cannot be read, breaks a WCON rule, or holds none of the ids
     */
    public List<Clip> load(SkeletonInputs.Input in) {
        Path key = in.file().toAbsolutePath().normalize();
        if (read.contains(key)) {
            return List.of();
        }
        List<Clip> out = new ArrayList<>();
        if (!SkeletonInputs.isWcon(in.file())) {
            read.add(key);
            out.add(new Clip(unique(in.name()), in.file(), null, SkeletonFile.read(in.file())));
            return out;
        }
        WconReader.Contents c = WconReader.readAll(in.file());
        for (Path p : c.files()) {
            read.add(p.toAbsolutePath().normalize());
        }
        for (WconReader.Worm w : c.worms()) {
            if (ids.isEmpty() || ids.contains(w.id())) {
                String name = c.worms().size() == 1 ? in.name() : in.name() + "-" + w.id().replaceAll("[^A-Za-z0-9._-]", "_");
                out.add(new Clip(unique(name), in.file(), w.id(), w.series()));
            }
        }
        if (out.isEmpty()) {
            throw new InputException(in.file() + ": no worm with id " + String.join(" or ", ids) + " (ids in the file: "
                    + c.ids() + ")");
        }
        return out;
    }

    private String unique(String name) {
        String n = name;
        for (int k = 2; taken.contains(n); k++) {
            n = name + "-" + k;
        }
        taken.add(n);
        return n;
    }
}
