package org.wormsim.batch;

import java.io.PrintWriter;
import java.util.List;

/** Runs one wormsim command line (the {@code cli} layer supplies it), returning its exit code. */
@FunctionalInterface
public interface CommandRunner {
    int run(List<String> args, PrintWriter out, PrintWriter err);
}
