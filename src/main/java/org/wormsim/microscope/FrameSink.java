package org.wormsim.microscope;

import java.io.IOException;
import org.wormsim.base.GrayImage;

/** Receives a clip's finished frames in order, on the encoder thread (a video file, a PNG folder). */
public interface FrameSink extends AutoCloseable {
    /** Writes frame {@code index}. */
    void write(int index, GrayImage frame) throws IOException;

    /** Finishes the output (e.g. flushes and closes the video file). */
    @Override
    void close() throws IOException;

    /** Both sinks, {@code a} first. */
    static FrameSink both(FrameSink a, FrameSink b) {
        return new FrameSink() {
            @Override
            public void write(int index, GrayImage frame) throws IOException {
                a.write(index, frame);
                b.write(index, frame);
            }

            @Override
            public void close() throws IOException {
                try (a) {
                    b.close();
                }
            }
        };
    }
}
