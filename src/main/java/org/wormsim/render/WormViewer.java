package org.wormsim.render;

import com.jme3.app.Application;
import com.jme3.app.SimpleApplication;
import com.jme3.app.state.AppState;
import com.jme3.input.KeyInput;
import com.jme3.input.controls.ActionListener;
import com.jme3.input.controls.KeyTrigger;
import com.jme3.math.ColorRGBA;
import com.jme3.system.AppSettings;
import com.jme3.texture.FrameBuffer;
import com.jme3.util.BufferUtils;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.wormsim.model.Body;
import org.wormsim.sim.Simulation;

/**
 * Windowed mode ({@code wormsim view}): the worm as lit boxes on an agar plane in a desktop window,
 * an orbit/pan/zoom camera, keys to pause (P, Space), single-step (N), change speed (+/−) and
 * follow the worm (F), and a HUD. Physics advances in fixed steps through {@link SimulationState};
 * the window only mirrors snapshots. Owns the window and its GL context: close it.
 */
public final class WormViewer implements AutoCloseable {
    private static final long TIMEOUT_S = 60;

    /**
     * What the viewer shows, read on the render thread.
     *
     * @param timeS simulated time, s
     * @param steps physics steps taken
     * @param paused whether playback is paused
     * @param speed playback speed, simulated s per wall s
     * @param following whether the camera follows the worm
     * @param hud the HUD's status line
     */
    public record Status(double timeS, long steps, boolean paused, double speed, boolean following, String hud) {
    }

    private final JmeLogging logging = new JmeLogging();
    private final App app;
    private final CompletableFuture<Void> started = new CompletableFuture<>();
    private final CompletableFuture<Void> closedFuture = new CompletableFuture<>();
    private boolean closed;

    private WormViewer(Simulation sim, Body body, int width, int height) {
        AppSettings s = GlBackend.forWindow().configure(new AppSettings(true));
        s.setTitle("wormsim view");
        s.setResolution(width, height);
        s.setAudioRenderer(null);
        s.setFrameRate(60);
        s.setVSync(false);
        s.setSamples(0);
        app = new App(sim, body);
        app.setSettings(s);
        app.setShowSettings(false);
        app.setPauseOnLostFocus(false);
    }

    /**
     * Opens the window and starts playback at real-time speed; returns once the scene is up.
     *
     * @throws GlUnavailableException when no display or GL is available, naming what to install
     */
    public static WormViewer open(Simulation sim, Body body, int width, int height) {
        WormViewer v = new WormViewer(sim, body, width, height);
        v.app.start(false);
        try {
            v.started.get(TIMEOUT_S, TimeUnit.SECONDS);
        } catch (ExecutionException | TimeoutException e) {
            v.close();
            Throwable c = e instanceof ExecutionException ? e.getCause() : e;
            throw new GlUnavailableException("cannot open the window (" + OffscreenRenderer.rootMessage(c) + "); on a machine without a GPU run "
                    + "under Xvfb with Mesa (apt-get install " + GlBackend.XVFB_PACKAGES + ")", c);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            v.close();
            throw new IllegalStateException("interrupted while opening the window", e);
        }
        return v;
    }

    /** Blocks until the user closes the window (Esc or the window's close button). */
    public void awaitClosed() throws InterruptedException {
        try {
            closedFuture.get();
        } catch (ExecutionException e) {
            throw new IllegalStateException("viewer failed: " + e.getCause(), e.getCause());
        }
    }

    /** The current status, read on the render thread. */
    public Status status() {
        return onRenderThread(() -> new Status(app.sim.timeS(), app.sim.steps(), app.sim.clock().paused(),
                app.sim.clock().speed(), app.camera.following(), app.hud.text()));
    }

    /** The next rendered frame (3D view and HUD), read back from the window. */
    public BufferedImage screenshot() {
        CompletableFuture<BufferedImage> f = new CompletableFuture<>();
        onRenderThread(() -> {
            app.grab.request(f);
            return null;
        });
        return await(f);
    }

    @Override
    public void close() {
        if (!closed) {
            closed = true;
            app.stop(true);
            closedFuture.complete(null);
        }
    }

    private <T> T onRenderThread(Callable<T> task) {
        CompletableFuture<T> f = new CompletableFuture<>();
        app.enqueue(() -> {
            try {
                f.complete(task.call());
            } catch (Exception | Error e) {
                f.completeExceptionally(e);
            }
        });
        return await(f);
    }

    private static <T> T await(java.util.concurrent.Future<T> f) {
        try {
            return f.get(TIMEOUT_S, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (ExecutionException | TimeoutException e) {
            throw new IllegalStateException("viewer did not answer: " + e, e);
        }
    }

    /** The jME application of the window. */
    private final class App extends SimpleApplication implements ActionListener {
        private final Simulation simulation;
        private final Body body;
        private final OrbitCameraState camera = new OrbitCameraState();
        private final ScreenGrab grab = new ScreenGrab();
        private SimulationState sim;
        private HudState hud;

        App(Simulation simulation, Body body) {
            super(new AppState[0]);
            this.simulation = simulation;
            this.body = body;
        }

        @Override
        public void simpleInitApp() {
            viewPort.setBackgroundColor(sky());
            WormScene scene = new WormScene(assetManager, body, WormScene.Style.VIEWER, 1);
            rootNode.attachChild(scene.node());
            sim = new SimulationState(simulation, scene);
            hud = new HudState(sim, camera);
            double[] c = SimulationState.centroidUm(simulation.state());
            camera.followPoint(c[0], c[1]);
            stateManager.attachAll(sim, camera, hud, grab);
            inputManager.addMapping("pause", key(KeyInput.KEY_P), key(KeyInput.KEY_SPACE));
            inputManager.addMapping("step", key(KeyInput.KEY_N), key(KeyInput.KEY_PERIOD));
            inputManager.addMapping("faster", key(KeyInput.KEY_EQUALS), key(KeyInput.KEY_ADD));
            inputManager.addMapping("slower", key(KeyInput.KEY_MINUS), key(KeyInput.KEY_SUBTRACT));
            inputManager.addMapping("follow", key(KeyInput.KEY_F));
            inputManager.addListener(this, "pause", "step", "faster", "slower", "follow");
            started.complete(null);
        }

        @Override
        public void onAction(String name, boolean pressed, float tpf) {
            if (!pressed) {
                return;
            }
            PlaybackClock c = sim.clock();
            switch (name) {
                case "pause" -> c.togglePause();
                case "step" -> c.singleStep();
                case "faster" -> c.faster();
                case "slower" -> c.slower();
                case "follow" -> camera.toggleFollow();
                default -> { }
            }
        }

        @Override
        public void simpleUpdate(float tpf) {
            if (sim.latest() != null) {
                double[] c = sim.centroidUm();
                camera.followPoint(c[0], c[1]);
            }
        }

        @Override
        public void destroy() {
            super.destroy();
            closedFuture.complete(null);
        }

        @Override
        public void handleError(String message, Throwable t) {
            RuntimeException e = new IllegalStateException(message + (t == null ? "" : ": " + t), t);
            started.completeExceptionally(e);
            closedFuture.completeExceptionally(e);
            stop();
        }
    }

    /** Reads the window's back buffer after everything (scene and HUD) was drawn. */
    private static final class ScreenGrab extends BareAppState {
        private CompletableFuture<BufferedImage> pending;

        void request(CompletableFuture<BufferedImage> f) {
            pending = f;
        }

        @Override
        public void postRender() {
            if (pending == null) {
                return;
            }
            Application app = getApplication();
            int w = app.getCamera().getWidth();
            int h = app.getCamera().getHeight();
            ByteBuffer buf = BufferUtils.createByteBuffer(w * h * 4);
            app.getRenderer().readFrameBuffer((FrameBuffer) null, buf);
            BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int p = ((h - 1 - y) * w + x) * 4;
                    img.setRGB(x, y, (buf.get(p) & 0xff) << 16 | (buf.get(p + 1) & 0xff) << 8 | (buf.get(p + 2) & 0xff));
                }
            }
            CompletableFuture<BufferedImage> f = pending;
            pending = null;
            f.complete(img);
        }
    }

    static ColorRGBA sky() {
        return new ColorRGBA(0.12f, 0.14f, 0.18f, 1f);
    }

    static KeyTrigger key(int code) {
        return new KeyTrigger(code);
    }
}
