package org.wormsim.physics.ode;

import java.util.List;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.model.WormConfig;

/** The default worm on the 3D engine with that engine's numerics ({@code --engine ode}: 20 ms steps). */
public final class OdeReference {
    private OdeReference() {
    }

    public static WormConfig config() {
        return ModelConfigs.loader().load(null, Engine.ODE_3D, null, List.of());
    }
}
