package org.wormsim.model;

/** Which controller drives the muscles (docs/MODEL.md §4). */
public enum ControllerKind {
    /** The clock-driven central pattern generator ({@link Cpg}). */
    CPG,
    /** Head and body bends switch the muscles by proprioceptive thresholds ({@link Proprioception}). */
    PROPRIOCEPTIVE
}
