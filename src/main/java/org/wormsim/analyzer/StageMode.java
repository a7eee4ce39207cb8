package org.wormsim.analyzer;

/** Whether the background's (the camera's) motion is measured, so that positions are on the plate. */
public enum StageMode {
    /** Not measured: positions stay in image pixels. */
    OFF,
    /** Measured on every frame ({@link StageMotion}). */
    ON,
    /** Measured over a probe at the clip's start and kept only when the background moved there. */
    AUTO
}
