package org.wormsim.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.wormsim.base.Bounds;
import org.wormsim.base.InputException;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.render.GlUnavailableException;
import org.wormsim.render.RenderBench;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim bench render}: offscreen frames per second at 640×480 and 1024×768. */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = "Benchmark offscreen rendering (draw + read back; then + microscope optics).")
public final class BenchRenderCommand implements Callable<Integer> {
    @Option(names = "--frames", defaultValue = "200", description = "Frames timed per size (default ${DEFAULT-VALUE}).")
    private int frames;

    @CommandLine.Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        Bounds.check("--frames", frames, 1, 100_000, "as many as render makes");
        Body body = ModelConfigs.defaults().body();
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "load average %.2f on %d cores%n",
                java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage(),
                Runtime.getRuntime().availableProcessors());
        out.println("size       backend  frames  render fps  ms/frame  cpu ms/frame  +optics fps");
        for (int[] s : new int[][] {{640, 480}, {1024, 768}}) {
            RenderBench.Result r;
            try {
                r = RenderBench.run(body, s[0], s[1], frames);
            } catch (GlUnavailableException e) {
                throw new InputException("bench render: " + e.getMessage());
            }
            out.printf(Locale.ROOT, "%-10s %-8s %6d  %10.1f  %8.2f  %12.2f  %11.1f%n", s[0] + "x" + s[1], r.backend(),
                    r.frames(), r.renderFps(), 1000 / r.renderFps(), r.renderCpuMs(), r.opticsFps());
            out.flush();
        }
        return 0;
    }
}
