package org.wormsim.sim;

import org.wormsim.model.WormConfig;
import org.wormsim.physics.WormPhysics;
import org.wormsim.physics.ode.OdeWorm;
import org.wormsim.physics.planar.PlanarWorm;

/** Builds the physics engine a config asks for ({@code numerics.engine}). */
public final class Engines {
    private Engines() {
    }

    public static WormPhysics create(WormConfig config) {
        return switch (config.numerics().engine()) {
            case ODE_3D -> new OdeWorm(config);
            case PLANAR -> new PlanarWorm(config);
        };
    }
}
