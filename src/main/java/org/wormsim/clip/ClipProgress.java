package org.wormsim.clip;

/** Told how the analysis of a clip advances, frame by frame (e.g. a progress bar on a terminal). */
public interface ClipProgress {
    /** Nothing shown. */
    ClipProgress NONE = new ClipProgress() {
        @Override
        public void start(String clip, int expectedFrames) {
        }

        @Override
        public void advance() {
        }

        @Override
        public void finish() {
        }
    };

    /** Clip {@code clip} begins; it is expected to hold {@code expectedFrames} frames (−1: unknown). */
    void start(String clip, int expectedFrames);

    /** One more frame analysed. */
    void advance();

    /** The clip's frames are all analysed. */
    void finish();
}
