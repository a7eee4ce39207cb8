package org.wormsim;

import org.junit.jupiter.api.Assertions;
import org.junit.jupiter.api.Assumptions;

/** What a test needs from the machine: skipped on a developer's machine without it, a failure in CI. */
public final class TestEnvironment {
    private TestEnvironment() {
    }

    /** True when the {@code CI} environment variable is set (and not "false"). */
    public static boolean inCi() {
        String ci = System.getenv("CI");
        return ci != null && !ci.isBlank() && !ci.equalsIgnoreCase("false");
    }

    /** Skips the test (or, in CI, fails it) unless {@code available}; {@code why} says what is missing. */
    public static void require(boolean available, String why) {
        if (available) {
            return;
        }
        if (inCi()) {
            Assertions.fail("CI must provide this: " + why);
        }
        String test = StackWalker.getInstance().walk(frames -> frames
                .filter(f -> f.getClassName().endsWith("Test"))
                .map(f -> f.getClassName().substring(f.getClassName().lastIndexOf('.') + 1) + "." + f.getMethodName())
                .findFirst().orElse("a test"));
        System.err.println("wormsim: " + test + " not checked on this machine (" + why
                + "); bash .ci/run installs what it needs and runs it");
        Assumptions.abort("skipped, " + why);
    }
}
