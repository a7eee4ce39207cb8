package org.wormsim.physics;

import org.wormsim.model.WormConfig;

/** Builds the physics engine a config asks for ({@code numerics.engine}). */
public final class Physics {
    private Physics() {
    }

    public static WormPhysics create(WormConfig config) {
        return switch (config.numerics().engine()) {
            case ODE_3D -> new OdeWorm(config);
            case PLANAR -> new PlanarWorm(config);
        };
    }
}
