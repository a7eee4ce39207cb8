package org.wormsim.physics;

import org.wormsim.io.ConfigLoader;
import org.wormsim.model.Engine;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;

/** The default worm on the 3D reference engine at its measured step (docs/PHYSICS.md §6: 5 ms). */
final class OdeReference {
    static final double STEP_MS = 5;

    private OdeReference() {
    }

    static WormConfig config() {
        return ConfigLoader.model().defaults().withNumerics(new Numerics(Engine.ODE_3D, STEP_MS, 10));
    }
}
