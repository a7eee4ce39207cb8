package org.wormsim.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import org.wormsim.io.InputException;

/** Opens the tagging window, or explains the headless alternatives when there is no display. */
final class TagWindowLauncher {
    private TagWindowLauncher() {
    }

    static int open(List<Path> files, PrintWriter out, PrintWriter err) {
        throw new InputException("the tagging window is not available in this build; use --head x,y or --auto");
    }
}
