package org.wormsim.model;

/**
 * Parameters of the proprioceptive controller (docs/MODEL.md §4.1, after Boyle, Berri &amp; Cohen
 * 2012). Motor weights are the CPG's ({@code cpg.weights}, Table 3).
 *
 * <p>Each value is checked against its range (docs/MODEL.md §8).
 *
 * @param headJoints H, the head joints (1 … H) the head oscillator drives, ≥ 1, fewer than the joints
 * @param headSensedJoints S, the head and neck joints (1 … S) whose summed D/V bend the head
 *     oscillator senses, ≥ 1, at most the joints
 * @param headThresholdRad θ_h, summed head bend at which the head switches side, rad
 * @param receptiveJoints R, how many joints just anterior to a body unit it senses (mean bend), ≥ 1,
 *     fewer than the joints
 * @param bodyThresholdRad θ_b, mean anterior bend at which a body unit switches side, rad
 * @param muscleTimeConstantMs τ_m, first-order lag of each muscle's activation behind its motor
 *     neuron, ms, &gt; 0
 * @param headAdaptationMs τ_a, time constant with which the head's threshold relaxes after each
 *     switch, θ_h e^{−(t − t_switch)/τ_a}, ms; 0 (the default) keeps it fixed
 */
public record Proprioception(int headJoints, int headSensedJoints, double headThresholdRad, int receptiveJoints,
        double bodyThresholdRad, double muscleTimeConstantMs, double headAdaptationMs) {
    public Proprioception {
        Check.range("headJoints", headJoints, 1, Body.MAX_SEGMENTS, "joints of a body, counted from the head");
        Check.range("headSensedJoints", headSensedJoints, 1, Body.MAX_SEGMENTS, "joints of a body, counted from the head");
        Check.range("headThresholdRad", headThresholdRad, 1e-3, 2 * Math.PI, "a bend summed over the head, at most a full turn");
        Check.range("receptiveJoints", receptiveJoints, 1, Body.MAX_SEGMENTS, "joints of a body, counted from the head");
        Check.range("bodyThresholdRad", bodyThresholdRad, 1e-4, Math.PI, "a joint bends at most π");
        Check.range("muscleTimeConstantMs", muscleTimeConstantMs, 1e-3, 10_000, "from an instant (1 µs) to 10 s");
        if (headAdaptationMs != 0) {
            Check.range("headAdaptationMs", headAdaptationMs, 1, 1e6, "0 (a fixed threshold), or from 1 ms to 1000 s");
        }
    }
}
