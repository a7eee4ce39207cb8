package org.wormsim.sim;

/** Receives the fraction of a long job done so far. */
@FunctionalInterface
public interface ProgressListener {
    ProgressListener NONE = fraction -> { };

    /** @param fraction done so far, 0 … 1, non-decreasing */
    void progress(double fraction);
}
