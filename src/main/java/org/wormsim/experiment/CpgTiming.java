package org.wormsim.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.wormsim.model.Cpg;
import org.wormsim.model.WormConfig;
import org.wormsim.report.Plots;

/**
 * "Changing λ or Δt_cpg sets the frequency, 1/(λ·Δt)": a grid of CPG intervals and wavelengths,
 * the measured body-wave frequency against the clock's, and what the timing does to speed,
 * amplitude and the body's wavelength.
 */
final class CpgTiming implements Experiment {
    static final double[] INTERVALS_MS = {100, 125, 150, 175, 200};
    static final double[] WAVELENGTHS = {14, 18, 22, 26};

    @Override
    public String name() {
        return "cpg-timing";
    }

    @Override
    public String claim() {
        return "the CPG interval Δt and wavelength λ set the body-wave frequency 1/(λ·Δt)";
    }

    @Override
    public List<Variant> variants(WormConfig base) {
        List<Variant> v = new ArrayList<>();
        for (double lambda : WAVELENGTHS) {
            for (double dt : INTERVALS_MS) {
                Map<String, Double> s = new LinkedHashMap<>();
                s.put("wavelength_joints", lambda);
                s.put("interval_ms", dt);
                s.put("clock_frequency_hz", 1000 / (lambda * dt));
                Cpg cpg = new Cpg(lambda, dt, base.cpg().weights(), base.cpg().direction(), base.cpg().reversals(),
                        base.cpg().omegaTurns(), base.cpg().turn(), base.cpg().behaviour());
                v.add(new Variant("λ " + (int) lambda + ", Δt " + (int) dt + " ms", s,
                        base.withCpg(cpg)));
            }
        }
        return v;
    }

    @Override
    public Map<String, Double> analyse(List<Outcome> o, Path dir) throws IOException {
        double worst = 0;
        List<Plots.Series> freq = new ArrayList<>();
        List<Plots.Series> speed = new ArrayList<>();
        List<Plots.Series> amp = new ArrayList<>();
        List<Plots.Series> wave = new ArrayList<>();
        int n = INTERVALS_MS.length;
        for (int l = 0; l < WAVELENGTHS.length; l++) {
            double[] clock = new double[n];
            double[][] y = new double[4][n];
            for (int i = 0; i < n; i++) {
                Outcome x = o.get(l * n + i);
                clock[i] = x.variant().settings().get("clock_frequency_hz");
                if (!x.ok()) {
                    java.util.Arrays.fill(y[0], i, i + 1, Double.NaN);
                    continue;
                }
                y[0][i] = x.features().frequencyHz();
                y[1][i] = x.features().meanForwardSpeedUmPerS();
                y[2][i] = x.features().amplitudePercent();
                y[3][i] = x.features().wavelengthBodyLengths();
                worst = Math.max(worst, Math.abs(y[0][i] / clock[i] - 1));
            }
            String name = "λ = " + (int) WAVELENGTHS[l] + " joints";
            freq.add(new Plots.Series(name, clock, y[0]));
            speed.add(new Plots.Series(name, clock, y[1]));
            amp.add(new Plots.Series(name, clock, y[2]));
            wave.add(new Plots.Series(name, clock, y[3]));
        }
        String x = "clock frequency 1/(λ·Δt) (Hz)";
        Plots.lines("Measured vs clock frequency", x, "measured body-wave frequency (Hz)", freq, false, dir.resolve("frequency.png"));
        Plots.lines("Speed", x, "forward speed (µm/s)", speed, false, dir.resolve("speed.png"));
        Plots.lines("Amplitude", x, "amplitude (% of length)", amp, false, dir.resolve("amplitude.png"));
        Plots.lines("Wavelength", x, "wavelength (body lengths)", wave, false, dir.resolve("wavelength.png"));
        Map<String, Double> f = new LinkedHashMap<>();
        f.put("worst_frequency_error_pct", 100 * worst);
        for (int l = 0; l < WAVELENGTHS.length; l++) {
            Outcome slow = o.get(l * n + n - 1);
            Outcome fast = o.get(l * n);
            String k = "lambda_" + (int) WAVELENGTHS[l];
            f.put(k + "_wavelength_body_lengths", o.get(l * n + 2).features().wavelengthBodyLengths());
            f.put(k + "_speed_um_per_s_at_dt_200", slow.features().meanForwardSpeedUmPerS());
            f.put(k + "_speed_um_per_s_at_dt_100", fast.features().meanForwardSpeedUmPerS());
            f.put(k + "_amplitude_pct_at_dt_200", slow.features().amplitudePercent());
            f.put(k + "_amplitude_pct_at_dt_100", fast.features().amplitudePercent());
        }
        return f;
    }
}
