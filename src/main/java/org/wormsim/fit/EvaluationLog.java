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
import org.wormsim.base.TextLines;
import org.wormsim.io.Decimal;

/**
 * {@code evaluations.csv}: one row per evaluation, in the order the search made them, appended as
 * they finish. Columns: {@code eval}; {@code u_<key>}, the point in unit-cube coordinates, written
 * exactly (Java's shortest round-trip form, so a resumed search sees bit-identical points); the
 * parameter values by key; {@code status} ({@code ok} or {@code failed}); {@code objective} (exact);
 * one {@code z2:<target>:<feature>} column per objective term (mean z², docs/FIT.md); the simulated
 * frequency, wavelength, amplitude and forward speed as measured for the first target; and
 * {@code failure}, the reason a run failed. Read back strictly: a torn last line (the process killed
 * while writing) is dropped, anything else malformed refused naming the line.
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
     * Reads the rows of an existing log (for {@code --resume}); the header must be this fit's and
     * every complete row well formed. A last line without its line end (torn: the fit was killed
     * while writing it) is dropped and cut from the file when it is the start of the next row; any
     * other malformed line is an {@link InputException} naming the file and the line.
     */
    List<Row> readBack() throws IOException {
        List<Row> out = new ArrayList<>();
        if (!Files.exists(file)) {
            return out;
        }
        long torn = -1;
        try (TextLines lines = TextLines.open(file)) {
            String line;
            while ((line = lines.next()) != null) {
                if (!lines.terminated() && (lines.lineNo() == 1 ? csvLine(header).startsWith(line)
                        : startsRow(line, out.size() + 1))) {
                    torn = lines.lineStart();
                } else if (!lines.terminated() && lines.lineNo() > 1) {
                    throw refused(lines, "garbage after the last row");
                } else if (lines.lineNo() == 1) {
                    if (!line.equals(csvLine(header))) {
                        throw new InputException(file + ": written by a different fit (its columns differ from this fit's"
                                + " free parameters and targets); use another --out or drop --resume");
                    }
                } else {
                    out.add(row(lines, line, out.size() + 1));
                }
            }
        }
        if (torn >= 0) {
            try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
                ch.truncate(torn);
            }
        }
        rows = out.size();
        return out;
    }

    /** Row {@code eval} of the log, checked cell by cell. */
    private Row row(TextLines lines, String line, int eval) {
        List<String> c = cells(line);
        if (c.size() != header.size()) {
            throw refused(lines, c.size() + " cells, the header has " + header.size());
        }
        String bad = badCell(c, eval);
        if (bad != null) {
            throw refused(lines, bad);
        }
        double[] u = new double[dim];
        for (int d = 0; d < dim; d++) {
            u[d] = Decimal.parse(c.get(1 + d));
        }
        return new Row(u, Decimal.parse(c.get(2 + 2 * dim)));
    }

    /** Whether a torn line is the start of row {@code eval}: its complete cells valid, the last a prefix. */
    private boolean startsRow(String line, int eval) {
        List<String> c = cells(line);
        String first = Integer.toString(eval);
        return c.size() <= header.size() && (c.size() > 1 ? first.equals(c.get(0)) : first.startsWith(c.get(0)))
                && badCell(c.subList(0, c.size() - 1), eval) == null;
    }

    /** What is wrong with the first of {@code c} that breaks its column's rule, or null. */
    private String badCell(List<String> c, int eval) {
        for (int i = 0; i < c.size(); i++) {
            String v = c.get(i);
            String col = header.get(i);
            boolean number = i > 0 && i < 1 + 2 * dim || i == 2 + 2 * dim;
            boolean optional = i > 2 + 2 * dim && i < header.size() - 1;
            boolean ok = i == 0 ? v.equals(Integer.toString(eval))
                    : i == 1 + 2 * dim ? v.equals("ok") || v.equals("failed")
                    : number || optional && !v.isEmpty() ? isNumber(v) : true;
            if (!ok) {
                return col + " '" + TextLines.printable(v) + "' is not " + (i == 0 ? "evaluation " + eval
                        : i == 1 + 2 * dim ? "ok or failed" : "a finite number");
            }
        }
        return null;
    }

    private static boolean isNumber(String v) {
        try {
            Decimal.parse(v);
            return true;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    private InputException refused(TextLines lines, String what) {
        return new InputException(file + ": line " + lines.lineNo() + ": " + what + " (only a torn last line, from a fit"
                + " killed while writing it, is dropped; mend the line or drop --resume)");
    }

    /** The cells of a CSV line, quoted cells unquoted; an unclosed quote runs to the end. */
    static List<String> cells(String line) {
        List<String> out = new ArrayList<>();
        StringBuilder cell = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char ch = line.charAt(i);
            if (quoted) {
                if (ch != '"') {
                    cell.append(ch);
                } else if (i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    cell.append('"');
                    i++;
                } else {
                    quoted = false;
                }
            } else if (ch == ',') {
                out.add(cell.toString());
                cell.setLength(0);
            } else if (ch == '"' && cell.length() == 0) {
                quoted = true;
            } else {
                cell.append(ch);
            }
        }
        out.add(cell.toString());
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
                double[] m = e.ok() && !e.measured().isEmpty() ? e.measured().get(0).get(f) : null;
                double v = m == null ? Double.NaN : m[0];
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
            String v = s.replace('\n', ' ').replace('\r', ' ');
            b.append(v.contains(",") || v.contains("\"") ? '"' + v.replace("\"", "\"\"") + '"' : v);
        }
        return b.toString();
    }
}
