package org.wormsim.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;

/** {@code wormsim simulate}: runs the worm headless and writes its skeletons. */
@Command(name = "simulate", mixinStandardHelpOptions = true, description = "Run the simulator headless.")
public final class SimulateCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("simulate is being built");
    }
}
