package org.wormsim.clip;

import java.io.PrintWriter;

/**
 * A one-line progress bar for clips ({@code wormsim analyze}): clip, bar, frames done, frames/s and time
 * left, redrawn at most five times a second with a carriage return. Silent when disabled (output
 * is not a terminal), so logs and tests see only the final summary.
 */
public final class ProgressLine implements ClipProgress {
    private static final long REDRAW_NS = 200_000_000L;
    private final PrintWriter out;
    private final boolean enabled;
    private String clip = "";
    private int expected;
    private int done;
    private long startNs;
    private long lastDrawNs;

    /** A bar drawn on {@code out}, or nothing unless {@code enabled} (a terminal). */
    public ProgressLine(PrintWriter out, boolean enabled) {
        this.out = out;
        this.enabled = enabled;
    }

    @Override
    public void start(String clipName, int expectedFrames) {
        clip = clipName;
        expected = expectedFrames;
        done = 0;
        startNs = System.nanoTime();
        lastDrawNs = 0;
    }

    @Override
    public void advance() {
        done++;
        long now = System.nanoTime();
        if (enabled && now - lastDrawNs >= REDRAW_NS) {
            lastDrawNs = now;
            draw(now);
        }
    }

    @Override
    public void finish() {
        if (enabled) {
            draw(System.nanoTime());
            out.print('\n');
            out.flush();
        }
    }

    private void draw(long now) {
        double s = (now - startNs) / 1e9;
        double fps = s > 0 ? done / s : 0;
        StringBuilder b = new StringBuilder("\r").append(clip).append(' ');
        if (expected > 0) {
            int width = 24;
            int filled = (int) Math.min(width, (long) width * done / expected);
            b.append('[').append("#".repeat(filled)).append(" ".repeat(width - filled)).append("] ");
            b.append(done).append('/').append(expected);
        } else {
            b.append(done);
        }
        b.append(String.format(java.util.Locale.ROOT, " frames  %.0f frames/s", fps));
        if (expected > 0 && fps > 0 && done < expected) {
            long left = Math.round((expected - done) / fps);
            b.append(String.format(java.util.Locale.ROOT, "  %d:%02d left", left / 60, left % 60));
        }
        b.append("   ");
        out.print(b);
        out.flush();
    }
}
