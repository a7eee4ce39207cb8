package org.wormsim.model;

/**
 * Which controller runs the worm and the proprioceptive controller's parameters (the CPG's are
 * {@link Cpg}).
 *
 * @param kind the controller
 * @param proprioceptive parameters of {@link ControllerKind#PROPRIOCEPTIVE}
 */
public record ControllerChoice(ControllerKind kind, Proprioception proprioceptive) {
    public ControllerChoice {
        Check.present("kind", kind);
        Check.present("proprioceptive", proprioceptive);
    }

    /** The same parameters with {@code k} running the worm. */
    public ControllerChoice withKind(ControllerKind k) {
        return new ControllerChoice(k, proprioceptive);
    }
}
