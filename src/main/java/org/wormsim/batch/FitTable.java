package org.wormsim.batch;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.Json;

/**
 * The merged outputs of independent fits, one per target: {@code fits.csv}, one row per fit in
 * the plan's order with its status, objective, evaluations and fitted parameter values, read from
 * each fit's {@code fit.json}.
 */
public final class FitTable {
    /** The merged table's file name. */
    public static final String CSV = "fits.csv";

    private FitTable() {
    }

    /** Writes {@code fits.csv}; returns a one-line report. */
    public static String write(Path dir) throws IOException {
        BatchPlan plan = BatchPlan.read(dir);
        Ledger ledger = new Ledger(dir);
        List<JsonNode> results = new ArrayList<>();
        Set<String> params = new LinkedHashSet<>();
        for (BatchPlan.PlanItem item : plan.items()) {
            Path f = dir.resolve(item.output()).resolve("fit.json");
            JsonNode r = ledger.done(item.id()) && Files.isRegularFile(f) ? Json.mapper().readTree(f.toFile()).path("result")
                    : null;
            if (r != null) {
                for (Iterator<String> it = r.path("parameters").fieldNames(); it.hasNext();) {
                    params.add(it.next());
                }
            }
            results.add(r);
        }
        StringBuilder b = new StringBuilder("fit,status,objective,evaluations");
        params.forEach(p -> b.append(',').append(p));
        b.append('\n');
        int done = 0;
        for (int i = 0; i < results.size(); i++) {
            JsonNode r = results.get(i);
            String id = plan.items().get(i).id();
            b.append(id).append(',').append(r != null ? "done" : ledger.status(id).map(s -> "failed").orElse("missing"));
            b.append(',').append(r == null ? "" : r.path("objective").asText());
            b.append(',').append(r == null ? "" : r.path("evaluations").asText());
            for (String p : params) {
                b.append(',').append(r == null || !r.path("parameters").has(p) ? "" : r.path("parameters").path(p).asText());
            }
            b.append('\n');
            done += r != null ? 1 : 0;
        }
        AtomicFile.writeString(dir.resolve(CSV), b.toString());
        return "fits: " + done + " of " + results.size() + " done, " + dir.resolve(CSV);
    }
}
