package org.wormsim.fit;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.wormsim.features.ClipFeatures;
import org.wormsim.io.FeatureTables.Named;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.physics.SimulationFailure;
import org.wormsim.report.Comparison;
import org.wormsim.report.FitReport;
import org.wormsim.report.HtmlReport;

/**
 * What a finished fit shows: the target vs the paper's model (preset {@code paper}) vs the fitted model, feature by
 * feature, as the report folder ({@link FitReport} with {@link HtmlReport} comparisons against
 * every clip target) and as the text printed at the end.
 */
public final class FitReportData {
    private final Evaluator evaluator;
    private final FitRun.Result result;
    private final Evaluator.Measurement paper;
    private final Evaluator.Measurement fitted;
    private final List<ClipFeatures> paperClips;
    private final List<ClipFeatures> fittedClips;
    private final double paperObjective;

    private FitReportData(Evaluator evaluator, FitRun.Result result) {
        this.evaluator = evaluator;
        this.result = result;
        this.paper = measuredOrNull(ModelConfigs.loader().load("paper", null, List.of()));
        this.fitted = measuredOrNull(evaluator.space().config(result.best().point()));
        this.paperClips = paper == null ? null : paper.clips();
        this.fittedClips = fitted == null ? null : fitted.clips();
        this.paperObjective = paper == null ? Objective.FAILED
                : evaluator.objective().score(evaluator.targets(), paper.values()).value();
    }

    /** Measures the paper's model and the fitted model against every target. */
    public static FitReportData of(Evaluator evaluator, FitRun.Result result) {
        return new FitReportData(evaluator, result);
    }

    /** Writes the report folder {@code dir}. */
    public void write(Path dir, double wallS) throws IOException {
        FitReportData d = this;
        List<String[]> links = new ArrayList<>();
        List<Target> ts = evaluator.targets();
        for (int i = 0; i < ts.size(); i++) {
            Target t = ts.get(i);
            if (t.clip() == null) {
                continue;
            }
            for (String side : new String[] {"paper", "fitted"}) {
                List<ClipFeatures> sims = side.equals("paper") ? d.paperClips : d.fittedClips;
                if (sims == null) {
                    continue;
                }
                String sub = side + "-vs-" + t.name().replaceAll("[^A-Za-z0-9._-]", "_");
                HtmlReport.write(new Comparison(List.of(new Named(side, sims.get(i))), List.of(new Named(t.name(), t.clip()))),
                        List.of(), dir.resolve(sub));
                links.add(new String[] {sub + "/index.html", side + " model vs " + t.name()});
            }
        }
        FitReport.write(new FitReport.Content(d.targetLines(), d.parameters(), d.features(), d.profiles(),
                d.paperObjective, result.best().score().value(), result.history(), links,
                String.format(Locale.ROOT, "%d evaluations in %.1f s.", result.evaluations(), wallS)), dir);
    }

    /** The text printed when a fit ends. */
    public String summaryText(Path out, double wallS) {
        FitReportData d = this;
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "wormsim fit: %d evaluations in %.1f s (%.0f per minute)%s -> %s%n",
                result.evaluations(), wallS, result.evaluations() * 60 / wallS, result.stopped() ? ", stopped early" : "", out));
        b.append(String.format(Locale.ROOT, "  objective J               paper %10.4g   fitted %10.4g%n", d.paperObjective,
                result.best().score().value()));
        b.append(String.format(Locale.ROOT, "  %-34s %18s %10s %10s%n", "feature", "target ± scale", "paper", "fitted"));
        for (FitReport.Feature f : d.features()) {
            b.append(String.format(Locale.ROOT, "  %-34s %9.4g ± %-6.3g %10.4g %10.4g%n", f.target() + " " + f.feature(),
                    f.value(), f.scale(), f.paper(), f.fitted()));
        }
        b.append("  parameters (paper -> fitted):\n");
        for (FitReport.Parameter p : d.parameters()) {
            b.append(String.format(Locale.ROOT, "    %-34s %10.4g -> %-10.4g [%s]%n", p.key(), p.paper(), p.fitted(), p.bounds()));
        }
        b.append("  ").append(FitRun.FITTED).append(" (load with --config), ").append(FitRun.EVALUATIONS)
                .append(", report/index.html\n");
        return b.toString();
    }

    /** Every scalar objective feature: target value and scale, paper and fitted values. */
    public com.fasterxml.jackson.databind.node.ArrayNode featuresJson() {
        com.fasterxml.jackson.databind.node.ArrayNode a = org.wormsim.base.Json.mapper().createArrayNode();
        for (FitReport.Feature f : features()) {
            com.fasterxml.jackson.databind.node.ObjectNode n = a.addObject();
            n.put("target", f.target());
            n.put("feature", f.feature());
            n.put("value", f.value());
            n.put("scale", f.scale());
            putNumber(n, "paper", f.paper());
            putNumber(n, "fitted", f.fitted());
        }
        return a;
    }

    private static void putNumber(com.fasterxml.jackson.databind.node.ObjectNode n, String key, double v) {
        if (Double.isFinite(v)) {
            n.put(key, v);
        } else {
            n.putNull(key);
        }
    }

    private Evaluator.Measurement measuredOrNull(WormConfig cfg) {
        try {
            return evaluator.measurement(cfg);
        } catch (SimulationFailure e) {
            return null;
        }
    }

    private List<String> targetLines() {
        List<String> out = new ArrayList<>();
        for (Target t : evaluator.targets()) {
            List<String> uses = t.goals().keySet().stream().map(Feature::shortName).toList();
            StringBuilder s = new StringBuilder(t.name() + ": " + t.description() + "; uses " + String.join(", ", uses));
            t.unusable().forEach((f, why) -> s.append("; not ").append(f.shortName()).append(": ").append(why));
            out.add(s.toString());
        }
        return out;
    }

    private List<FitReport.Parameter> parameters() {
        ParameterSpace paper = new ParameterSpace(ModelConfigs.loader().tree("paper", null, null, List.of()), evaluator.space().parameters());
        Map<String, Double> pv = paper.baseValues();
        List<FitReport.Parameter> out = new ArrayList<>();
        for (FreeParameter p : evaluator.space().parameters()) {
            String bounds = p.toString().substring(p.key().length() + 1);
            out.add(new FitReport.Parameter(p.key(), bounds, pv.get(p.key()), result.best().values().get(p.key())));
        }
        return out;
    }

    private List<FitReport.Feature> features() {
        List<FitReport.Feature> out = new ArrayList<>();
        List<Target> ts = evaluator.targets();
        for (int i = 0; i < ts.size(); i++) {
            Target t = ts.get(i);
            for (Map.Entry<Feature, Goal> g : t.goals().entrySet()) {
                if (g.getKey().profile()) {
                    continue;
                }
                out.add(new FitReport.Feature(t.name(), g.getKey().column(), g.getValue().values()[0],
                        g.getValue().scales()[0], values(paper, i, g.getKey())[0], values(fitted, i, g.getKey())[0]));
            }
        }
        return out;
    }

    private List<FitReport.Profile> profiles() {
        List<FitReport.Profile> out = new ArrayList<>();
        List<Target> ts = evaluator.targets();
        for (int i = 0; i < ts.size(); i++) {
            Target t = ts.get(i);
            for (Map.Entry<Feature, Goal> g : t.goals().entrySet()) {
                if (!g.getKey().profile()) {
                    continue;
                }
                ClipFeatures posFrom = t.clip() != null ? t.clip() : fittedClips != null ? fittedClips.get(i) : null;
                if (posFrom == null) {
                    continue;
                }
                String unit = g.getKey() == Feature.BEND ? "rad" : "rad/s";
                out.add(new FitReport.Profile(t.name(), g.getKey() == Feature.BEND ? "sd of bend" : "sd of angular velocity",
                        unit, posFrom.jointPositions(), g.getValue().values(), values(paper, i, g.getKey()),
                        values(fitted, i, g.getKey())));
            }
        }
        return out;
    }

    private static double[] values(Evaluator.Measurement m, int i, Feature f) {
        return m == null ? new double[] {Double.NaN} : m.values().get(i).get(f);
    }
}
