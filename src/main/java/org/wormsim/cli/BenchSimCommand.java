package org.wormsim.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;

/** {@code wormsim bench sim}: simulated seconds per wall-clock second. */
@Command(name = "sim", mixinStandardHelpOptions = true, description = "Benchmark the simulator.")
public final class BenchSimCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        throw new UnsupportedOperationException("bench sim is being built");
    }
}
