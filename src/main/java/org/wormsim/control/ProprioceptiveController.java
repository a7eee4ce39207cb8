package org.wormsim.control;

import java.util.Arrays;
import java.util.List;
import org.wormsim.model.BodyState;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.Proprioception;

/**
 * A proprioceptive controller after Boyle, Berri &amp; Cohen, "Gait modulation in C. elegans: an
 * integrated neuromechanical model", Front. Comput. Neurosci. 6:10 (2012), docs/MODEL.md §4.1: no clock; the rhythm comes from the
 * body's own bending, so it slows when the medium resists the bending.
 * <p>
 * Each joint k is a neural unit whose motor neurons drive one side: ventral, dorsal or (body units
 * at the start) neither; the two sides inhibit each other, so at most one is on.
 * <ul>
 * <li><b>Head</b> (joints 1 … H): a relaxation oscillator on the summed bend of the head and neck,
 * Θ = Σ_{j≤S} θ_j. Driving ventral, it switches to dorsal once Θ &gt; θ_h; driving dorsal, to ventral
 * once Θ &lt; −θ_h (hysteresis: between the thresholds it keeps its side). With an adaptation time
 * τ_a &gt; 0 the threshold relaxes after each switch, θ_h e^{−(t − t_s)/τ_a} with t_s the time of the
 * head's last switch (0 before the first): a head held bent against a heavy load switches before
 * its bend reaches θ_h (docs/MODEL.md §4.1).</li>
 * <li><b>Body</b> (joints k &gt; H): the unit senses the mean bend u_k of the R joints just anterior
 * to it (fewer next to the head) and switches to ventral once u_k &gt; θ_b, to dorsal once
 * u_k &lt; −θ_b, else keeps its side; so a bend made at the head is copied backwards unit by unit,
 * a travelling wave.</li>
 * </ul>
 * The neuron output (1 on the active side, 0 on the other) drives the muscles through a first-order
 * lag: all muscles are relaxed at t = 0 and at each update, Δt after the previous one (or after
 * t = 0), a ← a + (w_k·out − a)(1 − e^{−Δt/τ_m}), w_k the CPG weight of the joint. Left and right
 * cells of a side get the same activation (the planar body bends only D/V). The units switch in
 * head-to-tail order at each update, each reading the bends of that instant.
 */
public final class ProprioceptiveController implements Controller {
    /** Which side a unit's motor neurons drive; the other side is inhibited. */
    private enum Side {
        NONE, VENTRAL, DORSAL
    }

    private final Proprioception p;
    private final double[] weights;
    private final Side[] sides;
    private final double[] ventral;
    private final double[] dorsal;
    private double lastTimeS;
    private double headSwitchS;

    /**
     * @param p the controller's parameters
     * @param weights motor weight w_k of each joint, head first, each in [0, 1]; more joints than
     *     {@code p.headJoints()}
     */
    public ProprioceptiveController(Proprioception p, List<Double> weights) {
        if (weights.size() <= p.headJoints()) {
            throw new IllegalArgumentException("need more than " + p.headJoints() + " joints, got " + weights.size());
        }
        this.p = p;
        this.weights = weights.stream().mapToDouble(Double::doubleValue).toArray();
        this.sides = new Side[weights.size()];
        Arrays.fill(sides, Side.NONE);
        Arrays.fill(sides, 0, p.headJoints(), Side.VENTRAL);
        this.ventral = new double[weights.size()];
        this.dorsal = new double[weights.size()];
    }

    @Override
    public MuscleActivations update(double timeS, BodyState state) {
        if (state.jointCount() != sides.length) {
            throw new IllegalArgumentException(
                    "body has " + state.jointCount() + " joints, controller " + sides.length);
        }
        switchHead(timeS, state);
        for (int k = p.headJoints(); k < sides.length; k++) {
            sides[k] = switched(sides[k], anteriorBend(state, k), p.bodyThresholdRad());
        }
        double keep = Math.exp(-(timeS - lastTimeS) * 1000.0 / p.muscleTimeConstantMs());
        lastTimeS = timeS;
        for (int k = 0; k < sides.length; k++) {
            ventral[k] = weights[k] * (sides[k] == Side.VENTRAL ? 1 : 0) * (1 - keep) + ventral[k] * keep;
            dorsal[k] = weights[k] * (sides[k] == Side.DORSAL ? 1 : 0) * (1 - keep) + dorsal[k] * keep;
        }
        return activations();
    }

    private void switchHead(double timeS, BodyState state) {
        double bend = 0;
        for (int j = 0; j < p.headSensedJoints(); j++) {
            bend += state.dvAngle(j);
        }
        Side head = sides[0];
        double threshold = p.headAdaptationMs() > 0
                ? p.headThresholdRad() * Math.exp(-(timeS - headSwitchS) * 1000.0 / p.headAdaptationMs())
                : p.headThresholdRad();
        if (head == Side.VENTRAL && bend > threshold) {
            head = Side.DORSAL;
            headSwitchS = timeS;
        } else if (head == Side.DORSAL && bend < -threshold) {
            head = Side.VENTRAL;
            headSwitchS = timeS;
        }
        Arrays.fill(sides, 0, p.headJoints(), head);
    }

    private double anteriorBend(BodyState state, int k) {
        int from = Math.max(0, k - p.receptiveJoints());
        double sum = 0;
        for (int j = from; j < k; j++) {
            sum += state.dvAngle(j);
        }
        return sum / (k - from);
    }

    private static Side switched(Side s, double input, double threshold) {
        if (input > threshold) {
            return Side.VENTRAL;
        }
        if (input < -threshold) {
            return Side.DORSAL;
        }
        return s;
    }

    private MuscleActivations activations() {
        Muscle[] rows = Muscle.values();
        double[] a = new double[sides.length * rows.length];
        for (int k = 0; k < sides.length; k++) {
            for (Muscle m : rows) {
                a[k * rows.length + m.ordinal()] = m.ventral() ? ventral[k] : dorsal[k];
            }
        }
        return MuscleActivations.of(a);
    }
}
