package org.wormsim.render;

import java.awt.Robot;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Predicate;
import javax.imageio.ImageIO;
import org.wormsim.control.CpgController;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.planar.PlanarWorm;
import org.wormsim.sim.Simulation;

/**
 * Child-process half of the window test (it needs its own DISPLAY): opens the viewer on the planar
 * engine's crawling worm, lets it run 2 simulated seconds, presses pause and step, saves a screenshot to
 * {@code args[0]}. Keys go through the X server (XTest, via AWT's Robot) to the window under the
 * pointer, as a user's would. Prints what it saw; exits 0 when every check held, 1 otherwise.
 */
public final class ViewerProbe {
    private ViewerProbe() {
    }

    public static void main(String[] args) throws Exception {
        WormConfig cfg = ModelConfigs.loader().load(null, List.of("numerics.engine=PLANAR"));
        Body body = cfg.body();
        Simulation sim = new Simulation(new PlanarWorm(cfg), new CpgController(cfg.cpg()), cfg.numerics());
        int code = 1;
        try (WormViewer v = WormViewer.open(sim, body, 800, 600)) {
            Robot robot = new Robot();
            robot.setAutoDelay(30);
            robot.mouseMove(512, 384);
            WormViewer.Status s = waitFor(v, st -> st.timeS() >= 2.0, 30_000, "2 simulated seconds");
            System.out.println("ran: " + s);
            press(robot, KeyEvent.VK_P);
            WormViewer.Status paused = waitFor(v, WormViewer.Status::paused, 5_000, "pause");
            Thread.sleep(400);
            WormViewer.Status still = v.status();
            check(still.steps() == paused.steps(), "no steps while paused: " + paused.steps() + " → " + still.steps());
            press(robot, KeyEvent.VK_N);
            WormViewer.Status one = waitFor(v, st -> st.steps() == still.steps() + 1, 5_000, "one step");
            press(robot, KeyEvent.VK_N);
            waitFor(v, st -> st.steps() == one.steps() + 1, 5_000, "another step");
            System.out.println("stepped: " + v.status());
            press(robot, KeyEvent.VK_P);
            WormViewer.Status resumed = waitFor(v, st -> !st.paused() && st.steps() > one.steps() + 5, 5_000,
                    "resume");
            System.out.println("resumed: " + resumed);
            check(resumed.hud().contains("t = "), "HUD shows time: " + resumed.hud());
            press(robot, KeyEvent.VK_EQUALS);
            waitFor(v, st -> st.speed() == 2.0, 5_000, "faster (+)");
            press(robot, KeyEvent.VK_MINUS);
            waitFor(v, st -> st.speed() == 1.0, 5_000, "slower (-)");
            press(robot, KeyEvent.VK_F);
            waitFor(v, st -> !st.following(), 5_000, "follow off (F)");
            System.out.println("speed and follow keys: ok");
            WormViewer.Status gait = waitFor(v, st -> st.timeS() >= 5.5, 30_000, "half the HUD's gait window");
            check(gait.hud().matches("(?s).*speed -?[0-9.]+ um/s   frequency [0-9.]+ Hz   amplitude [0-9.]+ %.*"),
                    "HUD shows the gait: " + gait.hud());
            ImageIO.write(v.screenshot(), "png", Path.of(args[0]).toFile());
            System.out.println("screenshot: " + args[0]);
            code = 0;
        } catch (IllegalStateException | AssertionError e) {
            System.out.println("FAILED: " + e.getMessage());
        }
        System.exit(code);
    }

    private static void press(Robot robot, int key) {
        robot.keyPress(key);
        robot.keyRelease(key);
    }

    private static WormViewer.Status waitFor(WormViewer v, Predicate<WormViewer.Status> p, long ms, String what)
            throws InterruptedException {
        long end = System.currentTimeMillis() + ms;
        WormViewer.Status s = v.status();
        while (!p.test(s)) {
            if (System.currentTimeMillis() > end) {
                throw new IllegalStateException("timed out waiting for " + what + "; last " + s);
            }
            Thread.sleep(20);
            s = v.status();
        }
        return s;
    }

    private static void check(boolean ok, String what) {
        if (!ok) {
            throw new IllegalStateException(what);
        }
    }
}
