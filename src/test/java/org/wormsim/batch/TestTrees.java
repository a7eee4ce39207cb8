package org.wormsim.batch;

import java.io.IOException;
import java.nio.file.Path;

/** Test access to the batch layer's tree deletion. */
public final class TestTrees {
    private TestTrees() {
    }

    public static void delete(Path p) throws IOException {
        CommandItem.deleteTree(p);
    }
}
