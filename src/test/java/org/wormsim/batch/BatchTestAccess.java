package org.wormsim.batch;

import java.util.List;

/** Test access to package-private parts of the batch layer. */
public final class BatchTestAccess {
    private BatchTestAccess() {
    }

    public static String arraySpec(List<Integer> indices) {
        return Slurm.arraySpec(indices);
    }
}
