package org.wormsim.experiment;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.ToDoubleFunction;
import org.wormsim.features.ClipFeatures;
import org.wormsim.model.AgarLaw;
import org.wormsim.model.ControllerChoice;
import org.wormsim.model.ControllerKind;
import org.wormsim.model.Environment;
import org.wormsim.model.Film;
import org.wormsim.model.Fluid;
import org.wormsim.model.Medium;
import org.wormsim.model.WormConfig;
import org.wormsim.report.Plots;
import org.wormsim.sim.MeasuredRun;

/**
 * Gait adaptation (docs/MODEL.md §4.1): both controllers in Newtonian fluids from water (1 mPa·s)
 * to 10⁵ mPa·s and on the agar film, the film's drag also scaled up (×3, ×10, ×30, as far as the
 * film's range allows) because published estimates of agar's resistance differ by two orders of magnitude. Frequency,
 * wavelength, amplitude and speed are plotted against viscosity with the published values of
 * {@link PublishedGait}; a film is placed at the viscosity of the fluid whose normal drag equals
 * its lateral drag.
 * <p>
 * A proprioceptive rhythm slows with the load (a bend takes longer to reach its threshold), so its
 * runs are stretched in time with the lateral drag beyond that of 300 mPa·s: at 10⁵ mPa·s a run is
 * 333 times as long, sampled more coarsely (at most {@value #MAX_FRAMES} measured frames).
 */
final class GaitAdaptation implements Experiment {
    static final double[] VISCOSITIES_MPAS = {1, 3, 10, 30, 100, 300, 1000, 3000, 1e4, 3e4, 1e5};
    static final double[] FILM_SCALES = {1, 3, 10, 30};
    static final ControllerKind[] CONTROLLERS = {ControllerKind.PROPRIOCEPTIVE, ControllerKind.CPG};
    private static final double STRETCH_FROM_MPAS = 300;
    private static final int MAX_FRAMES = 5000;

    @Override
    public String name() {
        return "gait-adaptation";
    }

    @Override
    public String claim() {
        return "a proprioceptive worm slows its rhythm and shortens its wave as the load grows from water to "
                + "agar, a clock-driven CPG does not";
    }

    @Override
    public String defaultPreset() {
        return null;
    }

    @Override
    public List<Variant> variants(WormConfig base) {
        List<Variant> v = new ArrayList<>();
        for (ControllerKind k : CONTROLLERS) {
            WormConfig c = base.withController(new ControllerChoice(k, base.controller().proprioceptive()));
            for (double eta : VISCOSITIES_MPAS) {
                WormConfig w = c.withEnvironment(c.environment().inFluid(new Fluid(eta)));
                v.add(variant(k, String.format(Locale.ROOT, "%s, %s mPa·s", tag(k), number(eta)), eta, Double.NaN, w));
            }
            Environment e = c.environment();
            Environment agar = new Environment(e.gravityMPerS2(), Medium.AGAR, e.law(), e.friction(), e.film(), e.fluid());
            boolean film = agar.law() == AgarLaw.VISCOUS;
            for (double s : film ? FILM_SCALES : new double[] {1}) {
                Film f = agar.film();
                if (Math.max(f.axialDragNsPerM2(), f.lateralDragNsPerM2()) * s > Film.MAX_DRAG_NS_PER_M2) {
                    continue;
                }
                WormConfig w = c.withEnvironment(s == 1 ? agar : agar.withFilm(
                        new Film(f.axialDragNsPerM2() * s, f.lateralDragNsPerM2() * s, f.adhesionNPerM())));
                v.add(variant(k, String.format(Locale.ROOT, "%s, agar%s", tag(k), s == 1 ? "" : " film ×" + number(s)),
                        Double.NaN, s, w));
            }
        }
        return v;
    }

    private static Variant variant(ControllerKind k, String label, double eta, double filmScale, WormConfig w) {
        Map<String, Double> s = new LinkedHashMap<>();
        s.put("proprioceptive", k == ControllerKind.PROPRIOCEPTIVE ? 1.0 : 0.0);
        s.put("viscosity_mpa_s", eta);
        s.put("film_scale", filmScale);
        boolean viscous = w.environment().viscousDrag();
        s.put("lateral_drag_ns_per_m2", viscous ? w.environment().lateralDragNsPerM2(w.body()) : Double.NaN);
        s.put("axial_drag_ns_per_m2", viscous ? w.environment().axialDragNsPerM2(w.body()) : Double.NaN);
        s.put("equivalent_viscosity_mpa_s", equivalentViscosity(w));
        return new Variant(label, s, w);
    }

    /**
     * The viscosity of the fluid whose normal drag equals this medium's lateral drag, mPa·s; NaN
     * for Coulomb friction (no drag to compare: the run is not plotted against viscosity).
     */
    static double equivalentViscosity(WormConfig w) {
        return w.environment().viscousDrag()
                ? w.environment().lateralDragNsPerM2(w.body()) / new Fluid(1).normalDragNsPerM2(w.body()) : Double.NaN;
    }

    @Override
    public MeasuredRun.Plan plan(Variant v, MeasuredRun.Plan base) {
        double load = v.settings().get("equivalent_viscosity_mpa_s");
        double stretch = v.settings().get("proprioceptive") == 1 && !Double.isNaN(load)
                ? Math.max(1, load / STRETCH_FROM_MPAS) : 1;
        double seconds = base.seconds() * stretch;
        double warmup = base.warmupS() * stretch;
        double fps = Math.min(base.fps(), MAX_FRAMES / (seconds - warmup));
        return new MeasuredRun.Plan(seconds, warmup, fps, base.phaseRad());
    }

    @Override
    public Map<String, Double> analyse(List<Outcome> o, Path dir) throws IOException {
        List<Quantity> quantities = List.of(
                new Quantity("frequency_hz", "frequency (Hz)", ClipFeatures::frequencyHz),
                new Quantity("wavelength_body_lengths", "wavelength (body lengths)", ClipFeatures::wavelengthBodyLengths),
                new Quantity("amplitude_pct", "amplitude (% of length)", ClipFeatures::amplitudePercent),
                new Quantity("forward_speed_um_per_s", "forward speed (µm/s)", ClipFeatures::meanForwardSpeedUmPerS));
        List<PublishedGait.Point> published = PublishedGait.load();
        List<Plots.Panel> panels = new ArrayList<>();
        for (Quantity q : quantities) {
            List<Plots.Series> lines = new ArrayList<>();
            for (ControllerKind k : CONTROLLERS) {
                lines.add(series(o, k, false, q, tag(k) + " in fluids"));
                lines.add(series(o, k, true, q, tag(k) + " on agar films (×1, ×3, ×10, ×30)"));
            }
            panels.add(new Plots.Panel(q.label(), lines, PublishedGait.series(published, q.key())));
        }
        Plots.stacked("Gait against the load: fluids of rising viscosity and agar films",
                "viscosity, mPa·s (a film: the fluid of equal normal drag); log scale", panels, true,
                dir.resolve("gait_adaptation.png"));
        Map<String, Double> f = new LinkedHashMap<>();
        for (Outcome x : o) {
            String key = key(x.variant());
            for (Quantity q : quantities) {
                f.put(key + "_" + q.key(), x.ok() ? q.of().applyAsDouble(x.features()) : Double.NaN);
            }
            f.put(key + "_wave_fit", x.ok() ? x.features().waveFit() : Double.NaN);
        }
        double lo = f.get("proprioceptive_eta_1000_frequency_hz");
        double hi = f.get("proprioceptive_eta_100000_frequency_hz");
        f.put("proprioceptive_frequency_log_slope_1000_to_100000", Math.log(hi / lo) / Math.log(100));
        return f;
    }

    private static Plots.Series series(List<Outcome> o, ControllerKind k, boolean agar, Quantity q, String name) {
        List<Outcome> sel = o.stream().filter(x -> (x.variant().settings().get("proprioceptive") == 1)
                == (k == ControllerKind.PROPRIOCEPTIVE) && Double.isNaN(x.variant().settings().get("film_scale")) != agar)
                .toList();
        double[] xs = new double[sel.size()];
        double[] ys = new double[sel.size()];
        for (int i = 0; i < sel.size(); i++) {
            xs[i] = sel.get(i).variant().settings().get("equivalent_viscosity_mpa_s");
            ys[i] = sel.get(i).ok() ? q.of().applyAsDouble(sel.get(i).features()) : Double.NaN;
        }
        return new Plots.Series(name, xs, ys);
    }

    /** A findings key: {@code proprioceptive_eta_30}, {@code cpg_agar_x10}. */
    private static String key(Variant v) {
        String c = v.settings().get("proprioceptive") == 1 ? "proprioceptive" : "cpg";
        double s = v.settings().get("film_scale");
        return Double.isNaN(s) ? c + "_eta_" + number(v.settings().get("viscosity_mpa_s"))
                : c + "_agar" + (s == 1 ? "" : "_x" + number(s));
    }

    private static String tag(ControllerKind k) {
        return k == ControllerKind.PROPRIOCEPTIVE ? "proprioceptive" : "CPG";
    }

    private static String number(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }

    private record Quantity(String key, String label, ToDoubleFunction<ClipFeatures> of) {
    }
}
