package org.wormsim.cli;

import java.util.concurrent.Callable;
import org.wormsim.base.ImageSize;
import org.wormsim.base.InputException;
import org.wormsim.control.Controller;
import org.wormsim.model.WormConfig;
import org.wormsim.render.GlUnavailableException;
import org.wormsim.render.WormViewer;
import org.wormsim.sim.Engines;
import org.wormsim.sim.Simulation;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code wormsim view}: the live 3D worm in a window. */
@Command(name = "view", mixinStandardHelpOptions = true,
        description = {"Watch the simulated worm crawl in 3D.",
            "Keys: P/Space pause, N single step, +/- speed, F follow, Esc quit.",
            "Mouse: left drag orbit, right drag pan, wheel zoom."})
public final class ViewCommand implements Callable<Integer> {

    @CommandLine.Mixin
    private ModelOptions model = new ModelOptions();

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "1280x800",
            description = "Window size (default ${DEFAULT-VALUE}).")
    private ImageSize size;

    @Override
    public Integer call() throws InterruptedException {
        WormConfig cfg = model.load();
        try (Simulation sim = new Simulation(Engines.create(cfg), Controller.of(cfg, 0), cfg.numerics());
                WormViewer v = WormViewer.open(sim, cfg.body(), size.width(), size.height())) {
            v.awaitClosed();
        } catch (GlUnavailableException e) {
            throw new InputException("view: " + e.getMessage());
        }
        return 0;
    }
}
