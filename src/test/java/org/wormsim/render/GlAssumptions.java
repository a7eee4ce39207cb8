package org.wormsim.render;

import org.junit.jupiter.api.Assumptions;

/** Skips a rendering test, saying why, when this machine has no usable OpenGL. */
final class GlAssumptions {
    private GlAssumptions() {
    }

    static void assumeOffscreenGl() {
        try {
            GlBackend.forOffscreen();
        } catch (GlUnavailableException e) {
            Assumptions.abort("skipped, no OpenGL for offscreen rendering: " + e.getMessage());
        }
    }
}
