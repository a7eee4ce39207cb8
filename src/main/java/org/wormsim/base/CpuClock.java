package org.wormsim.base;

import java.lang.management.CompilationMXBean;
import java.lang.management.ManagementFactory;

/**
 * The JVM's clocks of work done, for speed figures that hold whatever else loads the machine: CPU
 * time of the calling thread and of the whole process (all threads, native ones too), the JIT's
 * compilation time, and the system's load average. Each is 0 (or NaN for the load) when the JVM
 * does not report it.
 */
public final class CpuClock {
    private CpuClock() {
    }

    /** CPU time of the calling thread so far, ns. */
    public static long threadNs() {
        return ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime();
    }

    /** CPU time of the whole process so far, ns. */
    public static long processNs() {
        return ManagementFactory.getOperatingSystemMXBean() instanceof com.sun.management.OperatingSystemMXBean os
                ? os.getProcessCpuTime() : 0;
    }

    /** Time the JIT has spent compiling so far, ms. */
    public static long jitMs() {
        CompilationMXBean c = ManagementFactory.getCompilationMXBean();
        return c != null && c.isCompilationTimeMonitoringSupported() ? c.getTotalCompilationTime() : 0;
    }

    /** The system's load average over the last minute, or NaN. */
    public static double loadAverage() {
        double l = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        return l < 0 ? Double.NaN : l;
    }
}
