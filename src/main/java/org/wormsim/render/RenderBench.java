package org.wormsim.render;

import org.wormsim.base.CpuClock;
import org.wormsim.microscope.MicroscopeOptics;
import org.wormsim.microscope.TopDownView;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * Offscreen rendering speed ({@code wormsim bench render}): frames per second of the microscope
 * scene drawn and read back at a given size, with and without the CPU optics. The worm is posed
 * kinematically (a travelling bend gliding across the field): a frame's cost does not depend on
 * where its pose came from, and the measure then needs no physics.
 */
public final class RenderBench {
    /**
     * @param width image width, px
     * @param height image height, px
     * @param frames frames timed (after warm-up)
     * @param backend the GL used
     * @param renderFps frames drawn and read back per second
     * @param renderCpuMs process CPU time per drawn frame, ms (all threads; independent of other load)
     * @param opticsFps frames per second with the microscope optics added (same thread)
     */
    public record Result(int width, int height, int frames, GlBackend backend, double renderFps, double renderCpuMs,
            double opticsFps) {
    }

    private RenderBench() {
    }

    /** Times {@code frames} offscreen frames at {@code width}×{@code height}. */
    public static Result run(Body body, int width, int height, int frames) {
        double umPerPx = 1600.0 / width;
        TopDownView view = new TopDownView(width, height, umPerPx, 0, 0);
        MicroscopeOptics optics = MicroscopeOptics.standard(1);
        try (OffscreenRenderer r = OffscreenRenderer.open(body, width, height, 1)) {
            for (int i = 0; i < 10; i++) {
                r.render(pose(body, i), view);
            }
            long c0 = CpuClock.processNs();
            long t0 = System.nanoTime();
            for (int i = 0; i < frames; i++) {
                r.render(pose(body, i), view);
            }
            long t1 = System.nanoTime();
            long c1 = CpuClock.processNs();
            for (int i = 0; i < frames; i++) {
                optics.apply(r.render(pose(body, i), view), i);
            }
            long t2 = System.nanoTime();
            return new Result(width, height, frames, r.backend(), frames / ((t1 - t0) / 1e9),
                    (c1 - c0) / 1e6 / frames, frames / ((t2 - t1) / 1e9));
        }
    }

    private static BodyState pose(Body body, int i) {
        double t = i / 25.0;
        return FlatPose.wave(body, t, 0.3, 200 - 160 * t % 400);
    }
}
