package org.wormsim.analyzer;

import java.util.Properties;

/**
 * JavaCPP's native-memory accounting for the process, set before any JavaCPP class loads. By
 * default every native allocation (each Mat, Size, Rect) reads the process's resident memory
 * under a global lock, so that a garbage collection can be forced when it exceeds
 * {@code org.bytedeco.javacpp.maxPhysicalBytes}: a guard for programs that leave native memory to
 * the collector. The pipeline frees every native buffer itself (one {@code PointerScope} per frame,
 * prepared frames closed), so the guard only costs time, and its lock is contended by the decode,
 * prepare and analysis threads. It is
 * turned off ({@code 0}) unless the user set it ({@code -Dorg.bytedeco.javacpp.maxPhysicalBytes=…}
 * or its lower-case spelling); JavaCPP's byte count of live allocations
 * ({@code org.bytedeco.javacpp.maxBytes}) stays as it is.
 */
public final class NativeMemory {
    static final String MAX_PHYSICAL_BYTES = "org.bytedeco.javacpp.maxPhysicalBytes";

    private NativeMemory() {
    }

    /** Turns JavaCPP's resident-memory guard off in {@code properties} unless already set there. */
    public static void configure(Properties properties) {
        if (properties.getProperty(MAX_PHYSICAL_BYTES) == null
                && properties.getProperty(MAX_PHYSICAL_BYTES.toLowerCase(java.util.Locale.ROOT)) == null) {
            properties.setProperty(MAX_PHYSICAL_BYTES, "0");
        }
    }
}
