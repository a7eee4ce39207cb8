package org.wormsim.render;

import com.jme3.app.SimpleApplication;
import com.jme3.app.state.AppState;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.post.SceneProcessor;
import com.jme3.profile.AppProfiler;
import com.jme3.renderer.Camera;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.renderer.queue.RenderQueue;
import com.jme3.system.AppSettings;
import com.jme3.system.JmeContext;
import com.jme3.texture.FrameBuffer;
import com.jme3.texture.Image;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.wormsim.base.GrayImage;
import org.wormsim.microscope.Appearance;
import org.wormsim.microscope.TopDownRenderer;
import org.wormsim.microscope.TopDownView;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * Offscreen mode, the {@link TopDownRenderer} of {@code wormsim render}: renders the microscope
 * scene of one worm or a plate of them into memory, top-down, with no window. The jME loop runs on its own thread;
 * {@link #render} hands it a snapshot and a view and waits for the grey pixels read back from a
 * frame buffer. Owns a GL context: close it.
 */
public final class OffscreenRenderer implements TopDownRenderer {
    private static final long START_TIMEOUT_S = 60;
    private static final long FRAME_TIMEOUT_S = 30;
    /** How long the render thread waits for work before drawing an idle frame, ms. */
    private static final long IDLE_WAIT_MS = 100;

    private final JmeLogging logging = new JmeLogging();
    private final int width;
    private final int height;
    private final App app;
    private final BlockingQueue<Request> requests = new LinkedBlockingQueue<>();
    private final CompletableFuture<Void> started = new CompletableFuture<>();
    private final GlBackend backend;
    private boolean closed;

    private record Request(List<BodyState> states, TopDownView view, CompletableFuture<GrayImage> result) {
    }

    private OffscreenRenderer(Body body, int width, int height, long seed, Appearance appearance) {
        this.width = width;
        this.height = height;
        backend = GlBackend.forOffscreen();
        AppSettings s = backend.configure(new AppSettings(true));
        s.setResolution(width, height);
        s.setAudioRenderer(null);
        s.setFrameRate(-1);
        s.setVSync(false);
        s.setSamples(0);
        s.setGammaCorrection(false);
        s.setUseInput(false);
        app = new App(body, seed, appearance);
        app.setSettings(s);
        app.setShowSettings(false);
        app.setPauseOnLostFocus(false);
    }

    /**
     * Starts a GL context and the scene.
     *
     * @param seed seeds the agar texture
     * @throws GlUnavailableException when no GL context can be made here, naming what to install
     */
    public static OffscreenRenderer open(Body body, int width, int height, long seed) {
        return open(body, width, height, seed, Appearance.standard());
    }

    /**
     * Starts a GL context and the scene, the worm drawn as {@code appearance} says (body core, halo).
     *
     * @throws GlUnavailableException when no GL context can be made here, naming what to install
     */
    public static OffscreenRenderer open(Body body, int width, int height, long seed, Appearance appearance) {
        OffscreenRenderer r = new OffscreenRenderer(body, width, height, seed, appearance);
        r.app.start(JmeContext.Type.OffscreenSurface, false);
        try {
            r.started.get(START_TIMEOUT_S, TimeUnit.SECONDS);
        } catch (ExecutionException | TimeoutException e) {
            r.abandon();
            Throwable c = e instanceof ExecutionException ? e.getCause() : e;
            throw new GlUnavailableException("OpenGL offscreen context failed (" + r.backend + ": " + rootMessage(c)
                    + "); install " + GlBackend.OSMESA_PACKAGE + " or run under Xvfb (" + GlBackend.XVFB_PACKAGES + ")", c);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            r.abandon();
            throw new IllegalStateException("interrupted while starting the renderer", e);
        }
        return r;
    }

    public GlBackend backend() {
        return backend;
    }

    /**
     * Renders the worms of {@code states} seen through {@code view} (whose size must be the
     * renderer's), all in one draw of the scene.
     */
    @Override
    public GrayImage render(List<BodyState> states, TopDownView view) {
        if (states.isEmpty()) {
            throw new IllegalArgumentException("need at least one body state");
        }
        if (view.width() != width || view.height() != height) {
            throw new IllegalArgumentException("view is " + view.width() + "×" + view.height()
                    + ", renderer " + width + "×" + height);
        }
        if (closed) {
            throw new IllegalStateException("renderer is closed");
        }
        CompletableFuture<GrayImage> f = new CompletableFuture<>();
        requests.add(new Request(List.copyOf(states), view, f));
        try {
            return f.get(FRAME_TIMEOUT_S, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while rendering", e);
        } catch (ExecutionException | TimeoutException e) {
            throw new IllegalStateException("offscreen frame failed: " + e, e);
        }
    }

    /**
     * Gives up on a context that never started: asks the loop to stop without waiting for it (a
     * context that failed to come up may never answer, and waiting would hang the caller).
     */
    private void abandon() {
        if (!closed) {
            closed = true;
            app.stop(false);
        }
    }

    /** Stops the loop and releases the GL context; idempotent. */
    @Override
    public void close() {
        if (!closed) {
            closed = true;
            app.stop(true);
        }
    }

    /** The jME application: one viewport drawing into a frame buffer that is read back. */
    private final class App extends SimpleApplication implements SceneProcessor {
        private final Body body;
        private final long seed;
        private final Appearance appearance;
        private WormScene scene;
        private FrameBuffer fb;
        private ByteBuffer rgba;
        private byte[] rgbaBytes;
        private Request current;
        private boolean ready;

        App(Body body, long seed, Appearance appearance) {
            super(new AppState[0]);
            this.body = body;
            this.seed = seed;
            this.appearance = appearance;
        }

        @Override
        public void simpleInitApp() {
            fb = new FrameBuffer(width, height, 1);
            fb.setDepthTarget(FrameBuffer.FrameBufferTarget.newTarget(Image.Format.Depth));
            fb.addColorTarget(FrameBuffer.FrameBufferTarget.newTarget(Image.Format.RGBA8));
            rgba = BufferUtils.createByteBuffer(width * height * 4);
            rgbaBytes = new byte[width * height * 4];
            viewPort.setOutputFrameBuffer(fb);
            viewPort.setBackgroundColor(new ColorRGBA(0.8f, 0.8f, 0.8f, 1f));
            viewPort.addProcessor(this);
            scene = new WormScene(assetManager, body, WormScene.Style.MICROSCOPE, seed, appearance);
            rootNode.attachChild(scene.node());
            started.complete(null);
        }

        @Override
        public void simpleUpdate(float tpf) {
            if (current != null) {
                return;
            }
            try {
                current = requests.poll(IDLE_WAIT_MS, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
            if (current != null) {
                scene.mirror(current.states());
                aim(cam, current.view());
            }
        }

        @Override
        public void handleError(String message, Throwable t) {
            RuntimeException e = new IllegalStateException(message + (t == null ? "" : ": " + t), t);
            started.completeExceptionally(e);
            if (current != null) {
                current.result().completeExceptionally(e);
            }
            Request r;
            while ((r = requests.poll()) != null) {
                r.result().completeExceptionally(e);
            }
            stop();
        }

        @Override
        public void initialize(RenderManager rm, ViewPort vp) {
            ready = true;
        }

        @Override
        public void reshape(ViewPort vp, int w, int h) {
        }

        @Override
        public boolean isInitialized() {
            return ready;
        }

        @Override
        public void preFrame(float tpf) {
        }

        @Override
        public void postQueue(RenderQueue rq) {
        }

        @Override
        public void postFrame(FrameBuffer out) {
            if (current == null) {
                return;
            }
            rgba.clear();
            renderer.readFrameBufferWithFormat(fb, rgba, Image.Format.RGBA8);
            rgba.rewind();
            rgba.get(rgbaBytes);
            byte[] grey = new byte[width * height];
            // GL rows run bottom to top; the frame's rows run top to bottom
            for (int y = 0; y < height; y++) {
                int src = (height - 1 - y) * width * 4;
                int dst = y * width;
                for (int x = 0; x < width; x++) {
                    int p = src + 4 * x;
                    int lum = (77 * (rgbaBytes[p] & 0xff) + 150 * (rgbaBytes[p + 1] & 0xff)
                            + 29 * (rgbaBytes[p + 2] & 0xff)) >> 8;
                    grey[dst + x] = (byte) lum;
                }
            }
            Request done = current;
            current = null;
            done.result().complete(GrayImage.wrap(width, height, grey));
        }

        @Override
        public void cleanup() {
        }

        @Override
        public void setProfiler(AppProfiler profiler) {
        }
    }

    /** The innermost cause's message, for a one-line report. */
    static String rootMessage(Throwable t) {
        Throwable c = t;
        while (c.getCause() != null && c.getCause() != c) {
            c = c.getCause();
        }
        return c.getMessage() != null ? c.getMessage() : c.toString();
    }

    /** Points an orthographic camera straight down so that it sees exactly {@code v}. */
    static void aim(Camera cam, TopDownView v) {
        float hw = (float) (v.width() * v.umPerPx() / 2);
        float hh = (float) (v.height() * v.umPerPx() / 2);
        cam.setParallelProjection(true);
        cam.setFrustum(10f, 10_000f, -hw, hw, hh, -hh);
        cam.setLocation(new Vector3f((float) v.centreXUm(), (float) v.centreYUm(), 2_000f));
        cam.lookAtDirection(new Vector3f(0, 0, -1), Vector3f.UNIT_Y);
    }
}
