package org.wormsim.video;

/** How many threads FFmpeg decodes a video file with. */
public enum DecoderThreads {
    /** FFmpeg's own choice (frames decoded in parallel on every core): the fastest decoding alone. */
    AUTO,
    /**
     * One thread for frames of at most {@value VideoFileSource#ONE_THREAD_MAX_PIXELS} pixels,
     * {@link #AUTO} above: such a frame decodes in less time than the analysis of it takes, so while
     * one core decodes and the other analyses, more decoding threads only take the analysing core's
     * time (docs/ANALYZER.md: {@code bench analyze} with and without {@code --decoder-threads
     * auto} on a 640×480 clip; at 1024×768 FFmpeg's own choice is faster again).
     */
    BESIDE_ANALYSIS;

    /** Whether a w × h frame is decoded on one thread. */
    public boolean oneThread(int width, int height) {
        return this == BESIDE_ANALYSIS && (long) width * height <= VideoFileSource.ONE_THREAD_MAX_PIXELS;
    }
}
