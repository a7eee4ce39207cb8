package org.wormsim.wcon;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.wormsim.base.Json;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * WCON files as another tracker writes them (no {@code @wormsim}): numeric ids 1, 2, …, one
 * record per worm, t, x, y in s and µm, written here from the specification's layout.
 */
public final class WconTestFiles {
    private WconTestFiles() {
    }

    /** Three different sliding sine worms of {@code frames} frames at 10 frames/s. */
    public static List<SkeletonSeries> threeWorms(int frames) {
        return List.of(new SyntheticWorm(1000, 20, 0.6, 0.4).series(10, frames, SyntheticWorm.table1()),
                new SyntheticWorm(1100, 16, 0.65, 0.3).series(10, frames, SyntheticWorm.table1()),
                new SyntheticWorm(900, 24, 0.55, 0.5).series(10, frames, SyntheticWorm.table1()));
    }

    /** Writes {@code worms} into one file, ids 1 … n. */
    public static Path write(Path file, List<SkeletonSeries> worms) throws IOException {
        ObjectNode root = Json.mapper().createObjectNode();
        ObjectNode units = root.putObject("units");
        units.put("t", "s");
        units.put("x", "um");
        units.put("y", "um");
        ArrayNode data = root.putArray("data");
        for (int w = 0; w < worms.size(); w++) {
            ObjectNode rec = data.addObject();
            rec.put("id", w + 1);
            ArrayNode t = rec.putArray("t");
            ArrayNode x = rec.putArray("x");
            ArrayNode y = rec.putArray("y");
            for (SkeletonFrame f : worms.get(w).frames()) {
                t.add(f.timeS());
                ArrayNode fx = x.addArray();
                ArrayNode fy = y.addArray();
                for (int i = 0; i < f.spine().size(); i++) {
                    fx.add(f.spine().x(i));
                    fy.add(f.spine().y(i));
                }
            }
        }
        Files.createDirectories(file.toAbsolutePath().getParent());
        Files.writeString(file, Json.mapper().writeValueAsString(root));
        return file;
    }
}
