package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Locale;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.Engine;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/**
 * The drag check both engines' fluid tests share. In a fluid, a straight worm moving rigidly along
 * or across its axis feels the resistive-force drag of slender-body theory (Gray &amp; Hancock 1955),
 * computed here independently of the model's code: c_T = 2πη/(ln(2L/a) − 1/2) along the body and
 * c_N = 4πη/(ln(2L/a) + 1/2) across it, per unit length, L the body length and a its largest
 * half-width. The worm (relaxed muscles) is started at a known velocity v0 and taken one step; the
 * drag force is the momentum lost over the step, F = M(v0 − v1)/h, and must equal c·L·v1 (the
 * implicit step's drag at the end-of-step velocity) within 5 %.
 */
public final class ResistiveForceDrag {
    /** The velocity v0 the worm is started at, m/s. */
    public static final double V0_M_PER_S = 1e-4;

    private ResistiveForceDrag() {
    }

    /** The default worm on {@code engine} ({@code planar} or {@code ode}) in a fluid of the given viscosity. */
    public static WormConfig fluid(String engine, double viscosityMPaS) {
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

    /**
     * Takes {@code w}, built from {@code c} and started rigidly at {@link #V0_M_PER_S} along world x
     * (or across, along y), one step and asserts that the momentum it lost is the resistive-force drag.
     */
    public static void assertDragOfOneStep(String engine, WormConfig c, WormPhysics w, double eta, boolean across) {
        Body body = c.body();
        double mass = 0;
        for (int i = 0; i < body.segmentCount(); i++) {
            mass += body.segmentMassKg(i);
        }
        double h = c.numerics().stepS();
        double v1 = measure(w, across, h);
        double dragForce = mass * (V0_M_PER_S - v1) / h;
        double expected = rft(body, eta, across) * body.lengthUm() * 1e-6 * v1;
        System.out.printf(Locale.ROOT, "fluid drag %s %s %.0f mPa·s: v1/v0 %.4f, force %.4g N, RFT %.4g N%n", engine,
                across ? "across" : "along", eta, v1 / V0_M_PER_S, dragForce, expected);
        assertEquals(expected, dragForce, 0.05 * expected);
    }
}
