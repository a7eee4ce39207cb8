package org.wormsim.control;

import org.wormsim.model.BodyState;
import org.wormsim.model.Cpg;
import org.wormsim.model.Direction;
import org.wormsim.model.Muscle;
import org.wormsim.model.MuscleActivations;

/**
 * The clock-driven central pattern generator of docs/MODEL.md §4. Interneuron activations a_k start at 0;
 * at every tick n (times n·Δt, n ≥ 1) each joint takes its anterior neighbour's previous value and
 * the head joint takes sin(2πn/λ); values hold between ticks. Motor activation is |a_k|·w_k,
 * routed to the ventral cells (MVL, MVR) when a_k &gt; 0 and to the dorsal cells (MDL, MDR) when
 * a_k &lt; 0 (cross-inhibition). An optional phase offset φ₀ makes the head take
 * sin(2πn/λ + φ₀), so seeded runs start the gait at different phases. With {@code cpg.direction}
 * backward, or after each time in {@code cpg.reversals}, the wave runs the other way: the tail
 * joint takes the oscillator's value and the pattern shifts toward the head. At each time in
 * {@code cpg.omegaTurns} a turn starts ({@link org.wormsim.model.Turn}): the wave runs forward and,
 * over the turn, every joint's weighted drive is blended toward full drive of the turn's side before
 * it reaches the muscles, joint by joint as the turn travels down the body with the wave (one joint
 * per tick), so the body bends into a deep C from the head back (the register itself runs on).
 * With {@code cpg.behaviour}'s rates the reversals and turns are drawn as the run goes
 * ({@link BehaviourDraw}) and then act as scheduled ones.
 */
public final class CpgController implements Controller {
    private final BehaviourDraw draw;
    private Cpg cpg;
    private final double[] interneurons;
    private final double phaseRad;
    private long ticks;

    /** The paper's CPG, head phase 0 at the start. */
    public CpgController(Cpg cpg) {
        this(cpg, 0.0);
    }

    /** @param phaseRad head oscillator phase offset φ₀, rad, finite */
    public CpgController(Cpg cpg, double phaseRad) {
        if (!Double.isFinite(phaseRad)) {
            throw new IllegalArgumentException("phase must be finite");
        }
        this.cpg = cpg;
        this.draw = cpg.behaviour().drawn() ? new BehaviourDraw(cpg.behaviour(), cpg.turn().durationS()) : null;
        this.phaseRad = phaseRad;
        this.interneurons = new double[cpg.weights().size()];
    }

    /** The clock CPG runs on time alone. */
    @Override
    public boolean readsBody() {
        return false;
    }

    @Override
    public MuscleActivations update(double timeS, BodyState state) {
        if (draw != null && draw.extendTo(timeS)) {
            cpg = cpg.withSchedules(draw.reversals(), draw.turns());
        }
        long due = (long) Math.floor(timeS * 1000.0 / cpg.intervalMs() + 1e-9);
        while (ticks < due) {
            tick();
        }
        return activations(timeS);
    }

    /**
     * Advances the pattern one tick. Forward, every joint takes its anterior neighbour's value and
     * the head joint the oscillator's; backward (after an odd number of reversals, or a backward
     * start), every joint takes its posterior neighbour's and the tail joint the oscillator's, so
     * the wave runs tail → head.
     */
    void tick() {
        ticks++;
        double value = Math.sin(2 * Math.PI * ticks / cpg.wavelengthJoints() + phaseRad);
        int n = interneurons.length;
        if (cpg.directionAt(ticks * cpg.intervalMs() / 1000.0) == Direction.FORWARD) {
            System.arraycopy(interneurons, 0, interneurons, 1, n - 1);
            interneurons[0] = value;
        } else {
            System.arraycopy(interneurons, 1, interneurons, 0, n - 1);
            interneurons[n - 1] = value;
        }
    }

    /** Interneuron activation a_k of joint {@code k} (0-based) after the ticks so far. */
    public double interneuron(int k) {
        return interneurons[k];
    }

    /** Number of ticks taken so far. */
    public long ticks() {
        return ticks;
    }

    /**
     * Motor activations from the register at {@code timeS}: each joint's signed drive w_k·a_k,
     * blended toward full drive of the turn's side by the turn's e as it reaches that joint,
     * e(t − kΔt) for joint k (0 the head), (1 − e) w_k a_k + e σ, goes to the ventral cells when
     * positive and to the dorsal ones when negative.
     */
    private MuscleActivations activations(double timeS) {
        Muscle[] rows = Muscle.values();
        double[] a = new double[interneurons.length * rows.length];
        int side = cpg.turn().side().sign();
        for (int k = 0; k < interneurons.length; k++) {
            double turn = cpg.turnAt(timeS - k * cpg.intervalMs() / 1000.0);
            double drive = (1 - turn) * interneurons[k] * cpg.weight(k) + turn * side;
            double motor = Math.abs(drive);
            for (Muscle m : rows) {
                boolean on = drive > 0 ? m.ventral() : drive < 0 && !m.ventral();
                a[k * rows.length + m.ordinal()] = on ? motor : 0;
            }
        }
        return MuscleActivations.of(a);
    }
}
