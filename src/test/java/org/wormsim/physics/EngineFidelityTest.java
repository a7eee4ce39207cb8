package org.wormsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.wormsim.model.WormConfig;

/**
 * The fast planar engine against the 3D reference on the default worm under the CPG: what they agree
 * on, and the measured size of what they do not (docs/PHYSICS.md "Fidelity: planar vs 3D").
 * <p>
 * Both engines run {@value #SECONDS} s (ODE at its reference step {@link OdeReference#STEP_MS} ms,
 * ≈ 1–2 min of CPU on a loaded 2-core machine; planar at its default 2.5 ms) and are measured by the
 * same {@link GaitMeasurement} over the last two CPG periods (6.6 s after {@value #WARMUP_S} s).
 * <p>
 * Measured in this test's window (2026-12-12): ODE 157.6 µm/s, amplitude 14.94 %, 0.314 Hz; planar
 * 146.8 µm/s (−6.9 %), 12.02 % (×0.80), 0.303 Hz; mean |θ_dv| planar/ODE J1–J7 0.98–1.01, J8–J16
 * 0.76–0.92, J17–J24 0.53–0.68; bend-profile correlation 0.973, both peaking at J11. (10 s runs
 * measured after 3.3 s: speed −5.3 %, amplitude ×0.76, J1–J7 within 5.4 %, J21 ×0.51, correlation
 * 0.959.) The gap is the roll moment of the lateral friction applied at the boxes' bottom face
 * (μ_lat = 10, lever arm r), carried by the twist-locked 3D chain: the same ODE run with its contacts
 * raised to the box centre height ({@link OdeOptions#frictionHeight()} = 1) gives 152.1 µm/s (+0.2 %
 * vs planar), 12.12 % (+3 %), bends J1–J20 within 10.5 %, profile correlation 0.997. This test keeps
 * the reference's default (bottom-face contacts) and so asserts the agreement that holds there:
 * identical body-wave frequency (planar exact, ODE within 15 %: its zero crossings jitter, 0.31–0.33
 * Hz), both head first, speed within 12 % (measured 5.3–6.9 %, noise floor of one ODE run ±3 %,
 * docs/PHYSICS.md §5.1), head and neck bends J1–J7 within 10 % (measured ≤ 5.4 %), bend profile
 * correlation ≥ 0.9 with its peak at J6–J14 in both, and amplitude and posterior bends (J8–J24) no
 * larger in the planar engine than ODE's (+5/10 % allowed for noise) and above 0.6× (amplitude) /
 * 0.4× (bends) of it (measured ≥ 0.76× and ≥ 0.51×, per-joint noise of small tail bends 7–13 %).
 * <p>
 * It fails for real defects: a sign error in either engine's joint or friction direction reverses
 * or stalls the crawl (head first, speed), isotropic or missing friction stops it (&lt; 5 % of the
 * anisotropic speed, docs/PHYSICS.md §9), a wrong CPG wiring changes the frequency or moves the
 * bend peak.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class EngineFidelityTest {
    static final double SECONDS = 8.25;
    static final double WARMUP_S = 1.65;
    /** The CPG's body-wave frequency 1/(λ Δt_cpg), Hz. */
    private static final double CPG_HZ = 1 / (22 * 0.15);

    private GaitMeasurement.Gait ode;
    private GaitMeasurement.Gait planar;

    @BeforeAll
    void runBothEngines() {
        WormConfig odeConfig = OdeReference.config();
        ode = GaitMeasurement.run(odeConfig, OdeWorm::new, SECONDS, WARMUP_S, 0.05);
        planar = GaitMeasurement.run(PlanarTestWorms.config(PlanarTestWorms.STEP_MS), PlanarWorm::new, SECONDS,
                WARMUP_S, 0.05);
        System.out.println("EngineFidelityTest ODE    " + ode.summary());
        System.out.println("EngineFidelityTest planar " + planar.summary());
    }

    @Test
    void bothCrawlHeadFirstAtTheCpgFrequency() {
        assertTrue(ode.speedUmPerS() > 100, "ODE forward speed " + ode.speedUmPerS());
        assertTrue(planar.speedUmPerS() > 100, "planar forward speed " + planar.speedUmPerS());
        // zero crossings of θ_dv: exact CPG frequency in the planar engine, jitter of the 3D joints (0.30–0.33 Hz)
        assertEquals(CPG_HZ, planar.frequencyHz(), 0.02 * CPG_HZ, "planar body-wave frequency");
        assertEquals(CPG_HZ, ode.frequencyHz(), 0.15 * CPG_HZ, "ODE body-wave frequency");
    }

    @Test
    void speedsAgreeWithinTwelvePercent() {
        double rel = planar.speedUmPerS() / ode.speedUmPerS() - 1;
        assertTrue(Math.abs(rel) < 0.12, String.format(Locale.ROOT, "planar %.1f vs ODE %.1f µm/s (%+.1f %%)",
                planar.speedUmPerS(), ode.speedUmPerS(), 100 * rel));
    }

    @Test
    void amplitudeIsSmallerInThePlanarEngineByTheMeasuredGap() {
        double ratio = planar.amplitudePct() / ode.amplitudePct();
        assertTrue(ratio > 0.6 && ratio < 1.05, String.format(Locale.ROOT, "planar %.2f %% vs ODE %.2f %% (×%.2f)",
                planar.amplitudePct(), ode.amplitudePct(), ratio));
    }

    @Test
    void bendProfilesHaveTheSameShape() {
        double[] o = ode.meanBend();
        double[] p = planar.meanBend();
        assertTrue(correlation(o, p) >= 0.9, "correlation of mean |bend| profiles " + correlation(o, p));
        int peakOde = argMax(o);
        int peakPlanar = argMax(p);
        assertTrue(peakOde >= 5 && peakOde <= 13, "ODE bend peaks at J" + (peakOde + 1));
        assertTrue(peakPlanar >= 5 && peakPlanar <= 13, "planar bend peaks at J" + (peakPlanar + 1));
        for (int k = 0; k < 7; k++) {
            assertEquals(o[k], p[k], 0.10 * o[k], "mean |bend| at J" + (k + 1));
        }
        for (int k = 7; k < o.length; k++) {
            double ratio = p[k] / o[k];
            assertTrue(ratio > 0.4 && ratio < 1.1, String.format(Locale.ROOT, "J%d planar %.4f vs ODE %.4f rad",
                    k + 1, p[k], o[k]));
        }
    }

    private static int argMax(double[] v) {
        int best = 0;
        for (int i = 1; i < v.length; i++) {
            if (v[i] > v[best]) {
                best = i;
            }
        }
        return best;
    }

    /** Pearson correlation of two equally long series. */
    static double correlation(double[] a, double[] b) {
        double ma = 0;
        double mb = 0;
        for (int i = 0; i < a.length; i++) {
            ma += a[i] / a.length;
            mb += b[i] / b.length;
        }
        double sab = 0;
        double saa = 0;
        double sbb = 0;
        for (int i = 0; i < a.length; i++) {
            sab += (a[i] - ma) * (b[i] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i] - mb) * (b[i] - mb);
        }
        return sab / Math.sqrt(saa * sbb);
    }
}
