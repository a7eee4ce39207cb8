package org.wormsim.render;

import com.jme3.app.SimpleApplication;
import com.jme3.app.state.AppState;
import com.jme3.system.AppSettings;
import com.jme3.system.JmeContext;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import org.wormsim.sim.FrameSampler;

/**
 * Headless mode: the simulation runs inside a jME application with no GL context at all. jME only
 * supplies the loop; each iteration records frames for a fixed wall-clock budget through a
 * {@link FrameSampler}, and the loop's tpf never reaches the physics, so the recorded states are
 * identical to a plain loop's.
 */
public final class HeadlessScene {
    /** Wall time spent simulating per loop iteration, ns. */
    private static final long BUDGET_NS = 50_000_000L;

    private HeadlessScene() {
    }

    /**
     * Runs {@code sampler} to its end inside a headless jME application; returns when done.
     * Exceptions thrown by the simulation (e.g. a simulation failure) are rethrown unchanged.
     */
    public static void run(FrameSampler sampler) {
        JmeLogging logging = new JmeLogging();
        CompletableFuture<Void> done = new CompletableFuture<>();
        SimpleApplication app = new SimpleApplication(new AppState[] {new SamplerState(sampler, done)}) {
            @Override
            public void simpleInitApp() {
            }

            @Override
            public void handleError(String message, Throwable t) {
                done.completeExceptionally(t != null ? t : new IllegalStateException(message));
                stop();
            }
        };
        AppSettings s = new AppSettings(true);
        s.setAudioRenderer(null);
        s.setFrameRate(-1);
        s.setUseInput(false);
        app.setSettings(s);
        app.setShowSettings(false);
        app.setPauseOnLostFocus(false);
        app.start(JmeContext.Type.Headless, false);
        try {
            done.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted during a headless run", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException re) {
                throw re;
            }
            throw new IllegalStateException("headless run failed: " + e.getCause(), e.getCause());
        } finally {
            app.stop(true);
            java.lang.ref.Reference.reachabilityFence(logging);
        }
    }

    /** Advances the sampler each loop iteration and stops the application when it is done. */
    private static final class SamplerState extends BareAppState {
        private final FrameSampler sampler;
        private final CompletableFuture<Void> done;

        SamplerState(FrameSampler sampler, CompletableFuture<Void> done) {
            this.sampler = sampler;
            this.done = done;
        }

        @Override
        public void update(float tpf) {
            if (done.isDone()) {
                return;
            }
            try {
                sampler.advance(BUDGET_NS);
            } catch (RuntimeException e) {
                done.completeExceptionally(e);
                return;
            }
            if (sampler.done()) {
                done.complete(null);
            }
        }
    }
}
