package org.wormsim.fit;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.wormsim.base.InputException;

/**
 * {@code evaluations.csv}: one row per evaluation, in the order the search made them, appended as
 * they finish. Columns: {@code eval}; {@code u_<key>}, the point in unit-cube coordinates, written
 * exactly (Java's shortest round-trip form, so a resumed search sees bit-identical points); the
 * parameter values by key; {@code status} ({@code ok} or {@code failed}); {@code objective} (exact);
 * one {@code z2:<target>:<feature>} column per objective term (mean z², docs/FIT.md); the simulated
 * frequency, wavelength, amplitude and forward speed as measured for the first target; and
 * {@code failure}, the reason a run failed. A torn last line (the process killed while writing) is
 * dropped when the log is read back.
 */
final class EvaluationLog implements AutoCloseable {
    /** One row read back: the point and its objective. */
    record Row(double[] point, double objective) {
    }

    private final Path file;
    private final List<String> header;
    private final int dim;
    private BufferedWriter out;
    private int rows;

    /**
     * @param header the columns after {@code eval} and the point: parameter keys, then the term names
     */
    EvaluationLog(Path file, List<FreeParameter> params, List<String> termNames) {
        this.file = file;
        this.dim = params.size();
        List<String> h = new ArrayList<>();
        h.add("eval");
        for (FreeParameter p : params) {
            h.add("u_" + p.key());
        }
        for (FreeParameter p : params) {
            h.add(p.key());
        }
        h.add("status");
        h.add("objective");
        for (String t : termNames) {
            h.add("z2:" + t);
        }
        for (Feature f : new Feature[] {Feature.FREQUENCY, Feature.WAVELENGTH, Feature.AMPLITUDE, Feature.SPEED}) {
            h.add("sim_" + f.column());
        }
        h.add("failure");
        this.header = List.copyOf(h);
    }

    /**
     * Reads the rows of an existing log (for {@code --resume}) and truncates a torn last line; the
     * header must be this fit's.
     */
    List<Row> readBack() throws IOException {
        List<Row> out = new ArrayList<>();
        if (!Files.exists(file)) {
            return out;
        }
        String text = Files.readString(file, StandardCharsets.UTF_8);
        int complete = text.lastIndexOf('\n') + 1;
        List<String> lines = text.substring(0, complete).lines().toList();
        if (lines.isEmpty()) {
            return out;
        }
        if (!lines.get(0).equals(csvLine(header))) {
            throw new InputException(file + ": written by a different fit (its columns differ from this fit's free"
                    + " parameters and targets); use another --out or drop --resume");
        }
        for (int i = 1; i < lines.size(); i++) {
            String[] c = lines.get(i).split(",", -1);
            double[] u = new double[dim];
            for (int d = 0; d < dim; d++) {
                u[d] = Double.parseDouble(c[1 + d]);
            }
            out.add(new Row(u, Double.parseDouble(c[1 + 2 * dim + 1])));
        }
        if (complete < text.length()) {
            try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
                ch.truncate(text.getBytes(StandardCharsets.UTF_8).length
                        - text.substring(complete).getBytes(StandardCharsets.UTF_8).length);
            }
        }
        rows = out.size();
        return out;
    }

    /** Opens the log for appending, writing the header if it is new. */
    void open() throws IOException {
        boolean fresh = !Files.exists(file) || Files.size(file) == 0;
        out = Files.newBufferedWriter(file, StandardCharsets.UTF_8, StandardOpenOption.CREATE, StandardOpenOption.APPEND);
        if (fresh) {
            out.write(csvLine(header));
            out.write('\n');
            out.flush();
        }
    }

    /** Appends evaluations and flushes. */
    void append(List<Evaluator.Evaluation> evals, List<String> termNames) throws IOException {
        for (Evaluator.Evaluation e : evals) {
            List<String> c = new ArrayList<>();
            c.add(Integer.toString(++rows));
            for (double u : e.point()) {
                c.add(Double.toString(u));
            }
            for (double v : e.values().values()) {
                c.add(Double.toString(v));
            }
            c.add(e.ok() ? "ok" : "failed");
            c.add(Double.toString(e.score().value()));
            Map<String, Double> terms = new java.util.HashMap<>();
            for (Objective.Term t : e.score().terms()) {
                terms.put(t.target() + ":" + t.feature().shortName(), t.meanSquaredZ());
            }
            for (String t : termNames) {
                Double z = terms.get(t);
                c.add(z == null ? "" : Double.toString(z));
            }
            for (Feature f : new Feature[] {Feature.FREQUENCY, Feature.WAVELENGTH, Feature.AMPLITUDE, Feature.SPEED}) {
                double v = e.ok() && !e.measured().isEmpty() ? e.measured().get(0).get(f)[0] : Double.NaN;
                c.add(Double.isFinite(v) ? Double.toString(v) : "");
            }
            c.add(e.ok() ? "" : e.failure());
            out.write(csvLine(c));
            out.write('\n');
        }
        out.flush();
    }

    int rows() {
        return rows;
    }

    @Override
    public void close() throws IOException {
        if (out != null) {
            out.close();
        }
    }

    private static String csvLine(List<String> cells) {
        StringBuilder b = new StringBuilder();
        for (String s : cells) {
            if (b.length() > 0) {
                b.append(',');
            }
            b.append(s.matches(".*[,\"\\n\\r].*") ? '"' + s.replace("\"", "\"\"").replace('\n', ' ') + '"' : s);
        }
        return b.toString();
    }
}
