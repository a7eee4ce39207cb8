package org.wormsim.clip;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.analyzer.FrameAnalysis;
import org.wormsim.analyzer.FrameAnalyzer;
import org.wormsim.base.InputException;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.video.FrameSource;
import org.wormsim.video.SourceFrame;

/**
 * Runs one clip on the cores in three stages joined by bounded queues: a decode thread reads frames
 * from the source, a prepare thread prepares each ({@link FrameAnalyzer#prepare}), and the calling
 * thread runs the rest of the pipeline on them in order. A failure in any of them stops all three
 * and is rethrown on the calling thread; nothing is left running, and prepared frames still queued
 * are closed.
 */
public final class FramePipeline {
    private static final int QUEUE = 8;
    private static final Object END = new Object();

    /**
     * Receives every frame in order with its analysis (null when the frame failed to decode) and
     * its centre-line frame, once it is final: frames of a coil come when the coil has been
     * resolved ({@link CoilResolution}).
     */
    @FunctionalInterface
    public interface Sink {
        void accept(SourceFrame frame, FrameAnalysis analysis, CentreLineFrame line) throws IOException;
    }

    private FramePipeline() {
    }

    /** Every frame of the source as a centre-line frame, in order, without stage positions. */
    public static List<CentreLineFrame> run(FrameSource src, FrameAnalyzer analyzer, Sink sink, ClipProgress progress)
            throws IOException {
        return run(src, analyzer, null, sink, progress, new String[1]);
    }

    /** As {@link #run(FrameSource, FrameAnalyzer, Sink, ClipProgress)}; {@code coilNote[0]} gets what the pose fit did. */
    public static List<CentreLineFrame> run(FrameSource src, FrameAnalyzer analyzer, Sink sink, ClipProgress progress,
            String[] coilNote) throws IOException {
        return run(src, analyzer, null, sink, progress, coilNote);
    }

    /**
     * Every frame of the source as a centre-line frame, in order; with {@code stage} non-null each
     * decoded frame also gets the plate position it gives ({@link StageTracking}). Frames that fail
     * to decode have none.
     */
    static List<CentreLineFrame> run(FrameSource src, FrameAnalyzer analyzer, StageTracking stage, Sink sink,
            ClipProgress progress, String[] coilNote) throws IOException {
        List<CentreLineFrame> out = new ArrayList<>();
        CoilResolution coils = new CoilResolution(analyzer.coils(), analyzer.roi(), r -> {
            out.add(r.line());
            sink.accept(r.source(), r.analysis(), r.line());
        });
        drive(src, analyzer, new Consumer() {
            @Override
            public void accept(SourceFrame f, FrameAnalyzer.Prepared prepared) throws IOException {
                if (prepared == null) {
                    coils.accept(new CoilResolution.Frame(f, null,
                            CentreLineFrame.without(f.index(), f.timeS(), FrameStatus.DECODE_ERROR)));
                    return;
                }
                FrameAnalysis a = analyzer.analyze(prepared);
                double[] w = a.ok() ? a.endWidthsPx() : new double[] {Double.NaN, Double.NaN};
                double[] at = stage == null ? null : stage.next(f.index(), f.timeS(), f.image(), a.maskBox());
                at = at == null ? new double[] {Double.NaN, Double.NaN} : at;
                coils.accept(new CoilResolution.Frame(f, a, new CentreLineFrame(f.index(), f.timeS(), a.status(),
                        a.pathPx()).withStage(at[0], at[1]).withEndWidths(w[0], w[1])));
            }

            @Override
            public void finish() throws IOException {
                coils.finish();
                coilNote[0] = coils.summary().note();
            }
        }, progress);
        return out;
    }

    /**
     * What {@code analyze} made of a clip without writing anything: frames read, worm-frames whose
     * clean path found the centre line ({@code ok}; on the plate path, of every worm), tracks (0 on
     * the single-worm path), the notes of the pose fits and of the stage motion, which say what
     * ran, and the stage motion's CPU time per frame measured, ms (0 when not measured).
     */
    public record Run(int frames, long okFrames, int tracks, String coils, String stage, double stageMsPerFrame) {
    }

    /**
     * Runs clip {@code input} from {@code src} as {@code analyze} would, its stage motion (or stage
     * log) included, without outputs.
     */
    public static Run analyse(Path input, FrameSource src, FrameAnalyzer analyzer, AnalyzerConfig config, double fps,
            ClipProgress progress) throws IOException {
        try (StageTracking stage = StageTracking.forClip(input, config)) {
            if (config.plate().single()) {
                String[] coils = {""};
                List<CentreLineFrame> frames = run(src, analyzer, stage, (f, a, line) -> { }, progress, coils);
                return new Run(frames.size(), frames.stream().filter(CentreLineFrame::ok).count(), 0, coils[0],
                        stage.note(), stage.cpuMsPerFrame());
            }
            long[] lines = {0};
            int[] frames = {0};
            PlateTracking plate = new PlateTracking(config, analyzer, stage, fps, (id, f, a, line) -> {
                lines[0] += line.ok() ? 1 : 0;
            }, (f, ids) -> frames[0]++);
            drive(src, analyzer, plate, progress);
            return new Run(frames[0], lines[0], plate.tracks().size(), plate.coilSummary().note(), stage.note(),
                    stage.cpuMsPerFrame());
        }
    }

    /**
     * What the calling thread does with each frame, in order: {@code prepared} is null when the frame
     * failed to decode; otherwise the consumer owns it and closes it (analysing it closes it).
     */
    interface Consumer {
        void accept(SourceFrame frame, FrameAnalyzer.Prepared prepared) throws IOException;

        /** After the last frame. */
        void finish() throws IOException;
    }

    /**
     * Decodes and prepares the source's frames on two threads and hands each to {@code consumer} on
     * the calling thread, in order; then {@link Consumer#finish}.
     */
    static void drive(FrameSource src, FrameAnalyzer analyzer, Consumer consumer, ClipProgress progress)
            throws IOException {
        BlockingQueue<Object> decoded = new ArrayBlockingQueue<>(QUEUE);
        BlockingQueue<Object> q = new ArrayBlockingQueue<>(QUEUE);
        Stop stop = new Stop();
        Thread t = new Thread(new Decoder(src, decoded, stop), "wormsim-decode");
        Thread tp = new Thread(new Preparer(analyzer, decoded, q, stop), "wormsim-prepare");
        t.setDaemon(true);
        tp.setDaemon(true);
        t.start();
        tp.start();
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
                    throw new IllegalStateException("decoding or preparing a frame failed", e);
                }
                Item item = (Item) o;
                consumer.accept(item.frame(), item.frame().decoded() ? item.prepared() : null);
                progress.advance();
            }
            consumer.finish();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InputException("interrupted");
        } finally {
            stop.set = true;
            drain(q);
            t.interrupt();
            tp.interrupt();
            try {
                t.join();
                tp.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            drain(q);
            decoded.clear();
        }
    }

    /** Releases the native memory of frames left in the queue when the run stops early. */
    private static void drain(BlockingQueue<Object> q) {
        Object o;
        while ((o = q.poll()) != null) {
            if (o instanceof Item item && item.prepared() != null) {
                item.prepared().close();
            }
        }
    }

    /** A decoded frame with its prepared form (null when it failed to decode). */
    private record Item(SourceFrame frame, FrameAnalyzer.Prepared prepared) {
    }

    /** Set by the consumer to stop the decode and prepare threads. */
    private static final class Stop {
        private volatile boolean set;
    }

    /** Puts {@code o}, giving up with an InterruptedException once {@code stop} is set. */
    private static void put(BlockingQueue<Object> q, Object o, Stop stop) throws InterruptedException {
        while (!q.offer(o, 100, TimeUnit.MILLISECONDS)) {
            if (stop.set) {
                throw new InterruptedException();
            }
        }
    }

    /** Passes a stage's failure on to the consumer, unless the consumer stops first. */
    private static void fail(BlockingQueue<Object> q, Throwable e, Stop stop) {
        try {
            put(q, e, stop);
        } catch (InterruptedException ie) {
            // stopped by the consumer
        }
    }

    /** The decode side: frames, then END, or the failure. */
    private static final class Decoder implements Runnable {
        private final FrameSource src;
        private final BlockingQueue<Object> q;
        private final Stop stop;

        Decoder(FrameSource src, BlockingQueue<Object> q, Stop stop) {
            this.src = src;
            this.q = q;
            this.stop = stop;
        }

        @Override
        public void run() {
            try {
                SourceFrame f;
                while (!stop.set && (f = src.next()) != null) {
                    put(q, f, stop);
                }
                put(q, END, stop);
            } catch (InterruptedException e) {
                // stopped by the consumer
            } catch (RuntimeException | Error e) {
                fail(q, e, stop);
            }
        }
    }

    /**
     * Between decoding and analysis: each decoded frame prepared ({@link FrameAnalyzer#prepare}:
     * polarity, background map) in frame order, on its own thread so that the cores share the work
     * however decoding and analysis weigh against each other; END and failures are passed on.
     */
    private static final class Preparer implements Runnable {
        private final FrameAnalyzer analyzer;
        private final BlockingQueue<Object> in;
        private final BlockingQueue<Object> out;
        private final Stop stop;

        Preparer(FrameAnalyzer analyzer, BlockingQueue<Object> in, BlockingQueue<Object> out, Stop stop) {
            this.analyzer = analyzer;
            this.in = in;
            this.out = out;
            this.stop = stop;
        }

        @Override
        public void run() {
            try {
                while (!stop.set) {
                    Object o = in.poll(100, TimeUnit.MILLISECONDS);
                    if (o == null) {
                        continue;
                    }
                    if (!(o instanceof SourceFrame f)) {
                        put(out, o, stop);
                        return;
                    }
                    FrameAnalyzer.Prepared p = f.decoded() ? analyzer.prepare(f.image()) : null;
                    try {
                        put(out, new Item(f, p), stop);
                    } catch (InterruptedException e) {
                        if (p != null) {
                            p.close();
                        }
                        throw e;
                    }
                }
            } catch (InterruptedException e) {
                // stopped by the consumer
            } catch (RuntimeException | Error e) {
                fail(out, e, stop);
            }
        }
    }
}
