package org.wormsim.cli;

import org.wormsim.io.InputException;
import org.wormsim.model.Engine;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.PlanarWorm;
import org.wormsim.physics.WormPhysics;

/**
 * The physics engine for a config, for the commands that run a live simulation ({@code view},
 * {@code render}). The planar engine is in this build; the full 3D engine is not merged yet, so
 * asking for it fails in one line saying how to choose the planar one.
 */
final class Engines {
    private Engines() {
    }

    static WormPhysics create(WormConfig config) {
        if (config.numerics().engine() == Engine.PLANAR) {
            return new PlanarWorm(config);
        }
        throw new InputException("the " + config.numerics().engine() + " engine is not in this build yet; "
                + "use the planar one: --set numerics.engine=PLANAR");
    }
}
