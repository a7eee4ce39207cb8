package org.wormsim.render;

/**
 * Skips a rendering test, saying why, when this machine has no usable OpenGL (or no Xvfb). In CI
 * (environment variable {@code CI} set, as CI services do) the same lack fails the test instead:
 * CI installs Mesa, so rendering tests must run there.
 */
public final class GlAssumptions {
    private GlAssumptions() {
    }

    public static void assumeOffscreenGl() {
        try {
            GlBackend.forOffscreen();
        } catch (GlUnavailableException e) {
            unavailable("no OpenGL for offscreen rendering: " + e.getMessage());
        }
    }

    /** Skips (or, in CI, fails) with {@code why}. */
    static void unavailable(String why) {
        org.wormsim.TestEnvironment.require(false, why);
    }
}
