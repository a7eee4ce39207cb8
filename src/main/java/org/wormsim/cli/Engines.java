package org.wormsim.cli;

import org.wormsim.io.InputException;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.WormPhysics;

/**
 * The physics engine for a config, for the commands that run a live simulation ({@code view},
 * {@code render}). Until the engines are merged, there is none: the commands say so in one line.
 */
final class Engines {
    private Engines() {
    }

    static WormPhysics create(WormConfig config) {
        throw new InputException("no physics engine in this build yet: the " + config.numerics().engine()
                + " engine is still being written");
    }
}
