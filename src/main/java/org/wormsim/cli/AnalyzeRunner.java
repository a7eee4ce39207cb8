package org.wormsim.cli;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.io.InputException;
import org.wormsim.skeleton.BodyFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.video.FrameSource;
import org.wormsim.video.SourceFrame;

/**
 * Runs one clip on both cores: a decode thread reads frames from the source into a bounded queue
 * while the calling thread runs the pipeline on them in order. A failure on either side stops both
 * and is rethrown on the calling thread; nothing is left running.
 */
final class AnalyzeRunner {
    private static final int QUEUE = 32;
    private static final Object END = new Object();

    /** Receives every frame with its analysis (null when the frame failed to decode). */
    @FunctionalInterface
    interface Sink {
        void accept(SourceFrame frame, FrameAnalysis analysis) throws IOException;
    }

    private AnalyzeRunner() {
    }

    /** Every frame of the source as a body-file frame, in order, without stage positions. */
    static List<BodyFrame> run(FrameSource src, FrameAnalyzer analyzer, Sink sink, AnalyzeProgress progress)
            throws IOException {
        return run(src, analyzer, null, sink, progress);
    }

    /**
     * Every frame of the source as a body-file frame, in order; with {@code stage} non-null each
     * decoded frame also gets the plate position it gives ({@link StageTracking}). Frames that fail
     * to decode have none.
     */
    static List<BodyFrame> run(FrameSource src, FrameAnalyzer analyzer, StageTracking stage, Sink sink,
            AnalyzeProgress progress) throws IOException {
        BlockingQueue<Object> q = new ArrayBlockingQueue<>(QUEUE);
        Decoder decoder = new Decoder(src, q);
        Thread t = new Thread(decoder, "wormsim-decode");
        t.setDaemon(true);
        t.start();
        List<BodyFrame> out = new ArrayList<>();
        try {
            while (true) {
                Object o = q.take();
                if (o == END) {
                    break;
                }
                if (o instanceof RuntimeException e) {
                    throw e;
                }
                if (o instanceof Throwable e) {
                    throw new IllegalStateException("decoding failed", e);
                }
                SourceFrame f = (SourceFrame) o;
                if (!f.decoded()) {
                    out.add(new BodyFrame(f.index(), f.timeS(), FrameStatus.DECODE_ERROR, null));
                    sink.accept(f, null);
                } else {
                    FrameAnalysis a = analyzer.analyze(f.image());
                    double[] w = a.ok() ? a.endWidthsPx() : new double[] {Double.NaN, Double.NaN};
                    double[] at = stage == null ? null : stage.next(f.timeS(), f.image(), a.maskBox());
                    at = at == null ? new double[] {Double.NaN, Double.NaN} : at;
                    out.add(new BodyFrame(f.index(), f.timeS(), a.status(), a.pathPx(), at[0], at[1], w[0], w[1]));
                    sink.accept(f, a);
                }
                progress.advance();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InputException("interrupted");
        } finally {
            decoder.stop = true;
            q.clear();
            t.interrupt();
            try {
                t.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        return out;
    }

    /** The decode side: frames, then END, or the failure. */
    private static final class Decoder implements Runnable {
        private final FrameSource src;
        private final BlockingQueue<Object> q;
        private volatile boolean stop;

        Decoder(FrameSource src, BlockingQueue<Object> q) {
            this.src = src;
            this.q = q;
        }

        @Override
        public void run() {
            try {
                SourceFrame f;
                while (!stop && (f = src.next()) != null) {
                    put(f);
                }
                put(END);
            } catch (InterruptedException e) {
                // stopped by the consumer
            } catch (RuntimeException | Error e) {
                try {
                    put(e);
                } catch (InterruptedException ie) {
                    // stopped by the consumer
                }
            }
        }

        private void put(Object o) throws InterruptedException {
            while (!q.offer(o, 100, TimeUnit.MILLISECONDS)) {
                if (stop) {
                    throw new InterruptedException();
                }
            }
        }
    }
}
