package org.wormsim.cli;

import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.control.Controller;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;
import org.wormsim.sim.Engines;
import org.wormsim.sim.Simulation;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code wormsim bench sim}: simulated seconds per wall-clock second (and per CPU second of the
 * simulating thread, i.e. on one core) for the default worm at the default numerics, after a JIT
 * warm-up run. Nothing is written; figures go into the README.
 */
@Command(name = "sim", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Benchmark the simulator: simulated seconds per wall-clock second.")
public final class BenchSimCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--seconds", defaultValue = "60", description = "Simulated seconds to time (default ${DEFAULT-VALUE}).")
    private double seconds;

    @Option(names = "--warmup", defaultValue = "5", description = "Simulated seconds run first, untimed (default ${DEFAULT-VALUE}).")
    private double warmup;

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Override
    public Integer call() {
        if (!(seconds > 0) || seconds > SimulateCommand.MAX_SECONDS || !(warmup >= 0)) {
            throw new InputException("--seconds must be in (0, " + (long) SimulateCommand.MAX_SECONDS
                    + "] and --warmup >= 0");
        }
        WormConfig cfg = model.load();
        if (warmup > 0) {
            run(cfg, warmup);
        }
        double[] t = run(cfg, seconds);
        PrintWriter out = spec.commandLine().getOut();
        long steps = Math.round(seconds / cfg.numerics().stepS());
        out.printf(Locale.ROOT, "engine %s, step %.3g ms, control %.3g ms, %.0f simulated s%n",
                cfg.numerics().engine(), cfg.numerics().stepMs(), cfg.numerics().controlIntervalMs(), seconds);
        out.printf(Locale.ROOT, "wall %.3f s, thread CPU %.3f s, %.1f µs per step%n", t[0], t[1], 1e6 * t[1] / steps);
        out.printf(Locale.ROOT, "speed: %.2f x real time (wall), %.2f x real time (one core, thread CPU)%n",
                seconds / t[0], seconds / t[1]);
        out.flush();
        return 0;
    }

    /** Runs the CPG worm for {@code s} simulated seconds; returns wall and thread-CPU seconds. */
    private static double[] run(WormConfig cfg, double s) {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        long cpu0 = mx.getCurrentThreadCpuTime();
        long wall0 = System.nanoTime();
        try (Simulation sim = new Simulation(Engines.create(cfg), Controller.of(cfg, 0), cfg.numerics())) {
            sim.advanceTo(s);
        }
        return new double[] {(System.nanoTime() - wall0) / 1e9, (mx.getCurrentThreadCpuTime() - cpu0) / 1e9};
    }
}
