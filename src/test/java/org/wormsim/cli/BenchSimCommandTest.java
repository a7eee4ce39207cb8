package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code bench sim --engine E} times the engine it is given and prints its speed (the README's figures
 * come from it). Not a timed assertion: it checks that the command runs the chosen engine at that
 * engine's numerics and prints a positive speed in both units.
 */
class BenchSimCommandTest {
    private static final Pattern SPEED = Pattern.compile(
            "speed: ([0-9.]+) x real time \\(wall\\), ([0-9.]+) x real time \\(one core, thread CPU\\)");

    @ParameterizedTest(name = "--engine {0}")
    @CsvSource({"ode, ODE_3D, 20.0", "planar, PLANAR, 2.50"})
    void printsTheSpeedOfTheChosenEngine(String engine, String name, String stepMs) {
        CliRun r = CliRun.of("bench", "sim", "--engine", engine, "--seconds", "1", "--warmup", "0");
        assertEquals(0, r.exit(), r.err());
        assertTrue(r.out().contains("engine " + name + ", step " + stepMs + " ms"), r.out());
        Matcher m = SPEED.matcher(r.out());
        assertTrue(m.find(), r.out());
        assertTrue(Double.parseDouble(m.group(1)) > 0 && Double.parseDouble(m.group(2)) > 0, r.out());
    }
}
