package org.wormsim.base;

import java.util.ArrayList;
import java.util.List;
import sun.misc.Signal;
import sun.misc.SignalHandler;

/**
 * Turns Ctrl-C (SIGINT) and {@code kill} (SIGTERM) into a call, while open, so that a long command
 * stops its work, writes what it has and ends with its own exit code (a shutdown hook could do the
 * writing, but the JVM would then exit 130 or 143 whatever the command returned). Java has no public
 * API for signals; this uses {@code sun.misc.Signal} of the {@code jdk.unsupported} module, and
 * falls back to a shutdown hook where a signal cannot be caught (the JVM runs with {@code -Xrs}).
 */
public final class Interruption implements AutoCloseable {
    private final List<Signal> caught = new ArrayList<>();
    private final List<SignalHandler> previous = new ArrayList<>();
    private final Thread hook;

    private Interruption(Runnable onInterrupt, Thread hook) {
        this.hook = hook;
        for (String name : new String[] {"INT", "TERM"}) {
            try {
                Signal s = new Signal(name);
                previous.add(Signal.handle(s, sig -> onInterrupt.run()));
                caught.add(s);
            } catch (IllegalArgumentException unavailable) {
                // this signal stays the JVM's; the shutdown hook covers it
            }
        }
    }

    /**
     * Calls {@code onInterrupt} (once per signal, on a signal thread) when the user interrupts the
     * process; {@code shutdownHook} runs instead if the JVM shuts down for another reason.
     */
    public static Interruption onInterrupt(Runnable onInterrupt, Thread shutdownHook) {
        Interruption i = new Interruption(onInterrupt, shutdownHook);
        Runtime.getRuntime().addShutdownHook(shutdownHook);
        return i;
    }

    /** Restores the signal handlers that were in place before, and drops the shutdown hook. */
    @Override
    public void close() {
        for (int k = 0; k < caught.size(); k++) {
            Signal.handle(caught.get(k), previous.get(k));
        }
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // the JVM is exiting: the hook is running and returns once the work is written
        }
    }
}
