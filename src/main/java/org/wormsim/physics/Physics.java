package org.wormsim.physics;

import org.wormsim.model.WormConfig;

/** Builds the physics engine a config asks for ({@code numerics.engine}). */
public final class Physics {
    private Physics() {
    }

    public static WormPhysics create(WormConfig config) {
        return switch (config.numerics().engine()) {
            case ODE_3D -> throw new org.wormsim.io.InputException("numerics.engine: ODE_3D is not in this build yet");
            case PLANAR -> new PlanarWorm(config);
        };
    }
}
