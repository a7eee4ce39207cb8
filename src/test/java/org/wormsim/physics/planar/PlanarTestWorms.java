package org.wormsim.physics.planar;

import java.util.List;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Engine;
import org.wormsim.model.Friction;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Numerics;
import org.wormsim.model.WormConfig;

/** Configurations and activations shared by the planar engine's tests. */
public final class PlanarTestWorms {
    /** The recommended planar step, ms. */
    static final double STEP_MS = 2.5;

    private PlanarTestWorms() {
    }

    /**
     * The paper's worm (preset {@code paper}: Coulomb friction, whose solver these tests exercise) on
     * the planar engine at {@code stepMs}, control every 10 ms.
     */
    static WormConfig config(double stepMs) {
        return ModelConfigs.loader().load("paper", null, List.of()).withNumerics(new Numerics(Engine.PLANAR, stepMs, 10));
    }

    static WormConfig config(double stepMs, double axial, double lateral) {
        return config(stepMs).withFriction(new Friction(axial, lateral));
    }

    /** Both cells of one side of joint {@code joint} (0-based) at activation {@code a}; all else relaxed. */
    public static MuscleActivations side(int joints, int joint, boolean ventral, double a) {
        double[] v = new double[joints * 4];
        for (Muscle m : Muscle.values()) {
            if (m.ventral() == ventral) {
                v[joint * 4 + m.ordinal()] = a;
            }
        }
        return MuscleActivations.of(v);
    }
}
