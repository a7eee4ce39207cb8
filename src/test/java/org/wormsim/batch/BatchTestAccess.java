package org.wormsim.batch;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** Test access to package-private parts of the batch layer. */
public final class BatchTestAccess {
    private BatchTestAccess() {
    }

    public static void deleteTree(Path p) throws IOException {
        CommandItem.deleteTree(p);
    }

    public static String arraySpec(List<Integer> indices) {
        return Slurm.arraySpec(indices);
    }
}
