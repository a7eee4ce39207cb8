package org.wormsim.batch;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.IoProblem;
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

    /** Writes {@code fits.csv}; a fit whose result cannot be trusted keeps its row, marked, and is left out. */
    public static BatchMerge.Merged write(Path dir) throws IOException {
        BatchPlan plan = BatchPlan.read(dir);
        Ledger ledger = new Ledger(dir);
        List<JsonNode> results = new ArrayList<>();
        Set<String> params = new LinkedHashSet<>();
        List<String> states = new ArrayList<>();
        List<String> leftOut = new ArrayList<>();
        for (BatchPlan.PlanItem item : plan.items()) {
            Path f = dir.resolve(item.output()).resolve("fit.json");
            java.util.Optional<Ledger.Status> status = ledger.status(item.id());
            boolean done = status.isPresent() && status.get().state() == Ledger.State.DONE;
            JsonNode r = null;
            String why = null;
            if (done) {
                try {
                    r = Json.mapper().readTree(f.toFile()).get("result");
                    why = r == null || !r.isObject() ? f + ": no result" : null;
                } catch (IOException e) {
                    why = f + ": " + IoProblem.reason(e);
                }
                r = why == null ? r : null;
                why = why == null ? null : "done, but its result cannot be read: " + why + "; --resume redoes it";
                if (why != null) {
                    ledger.record(new Ledger.Status(item.id(), Ledger.State.FAILED, -1, why, 0));
                }
            }
            if (r != null) {
                for (Iterator<String> it = r.path("parameters").fieldNames(); it.hasNext();) {
                    params.add(it.next());
                }
                states.add("done");
            } else {
                String[] n = BatchMerge.notUsed(status, why);
                states.add(n[0]);
                leftOut.add(item.id() + " (" + n[0] + ": " + n[1] + ")");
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
            b.append(id).append(',').append(states.get(i));
            b.append(',').append(r == null ? "" : r.path("objective").asText());
            b.append(',').append(r == null ? "" : r.path("evaluations").asText());
            for (String p : params) {
                b.append(',').append(r == null || !r.path("parameters").has(p) ? "" : r.path("parameters").path(p).asText());
            }
            b.append('\n');
            done += r != null ? 1 : 0;
        }
        AtomicFile.writeString(dir.resolve(CSV), b.toString());
        return new BatchMerge.Merged("fits: " + done + " of " + results.size() + " done, " + dir.resolve(CSV), leftOut);
    }
}
