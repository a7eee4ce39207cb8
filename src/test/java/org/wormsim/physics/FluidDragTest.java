package org.wormsim.physics;

import org.wormsim.model.Engine;

import org.wormsim.io.ModelConfigs;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Locale;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/**
 * In a fluid, a straight worm moving rigidly along or across its axis feels the resistive-force
 * drag of slender-body theory (Gray &amp; Hancock 1955), computed here independently of the model's
 * code: c_T = 2πη/(ln(2L/a) − 1/2) along the body and c_N = 4πη/(ln(2L/a) + 1/2) across it, per unit
 * length, L the body length and a its largest half-width. The worm (relaxed muscles) is started
 * at a known velocity v0 and taken one step; the drag force is the momentum lost over the step,
 * F = M(v0 − v1)/h, and must equal c·L·v1 (the implicit step's drag at the end-of-step velocity)
 * within 5 %, on both engines, in water and at 1000 mPa·s.
 */
class FluidDragTest {
    private static WormConfig config(String engine, double viscosityMPaS) {
        return ModelConfigs.loader().load(null, Engine.named(engine), null,
                List.of("environment.medium=FLUID", "environment.fluid.viscosityMPaS=" + viscosityMPaS));
    }

    private static double rft(Body body, double viscosityMPaS, boolean across) {
        double a = 0;
        for (int i = 0; i < body.segmentCount(); i++) {
            a = Math.max(a, body.segment(i).radiusUm());
        }
        double log = Math.log(2 * body.lengthUm() / a);
        double eta = viscosityMPaS * 1e-3;
        return across ? 4 * Math.PI * eta / (log + 0.5) : 2 * Math.PI * eta / (log - 0.5);
    }

    /** Mean velocity of the skeleton points over one step, m/s, along world x (the body axis) or y. */
    private static double measure(WormPhysics w, boolean across, double stepS) {
        BodyState before = w.snapshot();
        w.step(MuscleActivations.relaxed(24));
        BodyState after = w.snapshot();
        int axis = across ? 1 : 0;
        double d = 0;
        for (int i = 0; i <= 25; i++) {
            d += (after.point(i, axis) - before.point(i, axis)) / 26;
        }
        return d * 1e-6 / stepS;
    }

    @ParameterizedTest(name = "{0}, {1} mPa·s, {2}")
    @CsvSource({"planar, 1, along", "planar, 1, across", "planar, 1000, across", "ode, 1, along", "ode, 1, across",
        "ode, 1000, along"})
    void aStraightWormFeelsTheResistiveForceDragOfItsVelocity(String engine, double eta, String direction) {
        boolean across = direction.equals("across");
        WormConfig c = config(engine, eta);
        Body body = c.body();
        double mass = 0;
        for (int i = 0; i < body.segmentCount(); i++) {
            mass += body.segmentMassKg(i);
        }
        double h = c.numerics().stepS();
        double v0 = 1e-4;
        double v1;
        try (WormPhysics w = engine.equals("ode") ? new OdeWorm(c) : new PlanarWorm(c)) {
            if (w instanceof OdeWorm o) {
                for (int i = 0; i < body.segmentCount(); i++) {
                    o.body(i).setLinearVel(across ? 0 : OdeUnits.velocity(v0), across ? OdeUnits.velocity(v0) : 0, 0);
                }
            } else {
                ((PlanarWorm) w).setRigidVelocity(across ? 0 : v0, across ? v0 : 0);
            }
            v1 = measure(w, across, h);
        }
        double dragForce = mass * (v0 - v1) / h;
        double expected = rft(body, eta, across) * body.lengthUm() * 1e-6 * v1;
        System.out.printf(Locale.ROOT, "fluid drag %s %s %.0f mPa·s: v1/v0 %.4f, force %.4g N, RFT %.4g N%n", engine,
                direction, eta, v1 / v0, dragForce, expected);
        assertEquals(expected, dragForce, 0.05 * expected);
    }
}
