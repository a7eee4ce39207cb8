package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.wormsim.io.FileMutations;

/**
 * The fit ledger {@code evaluations.csv} of random fits: 1–4 free parameters, 1–3 objective
 * terms, 0–20 evaluations with any finite points and objectives, failures whose reasons hold
 * commas, quotes, line breaks and non-ASCII text. A written log reads back as the same points and
 * objectives; a log cut anywhere in its last row (a killed fit) reads back without that row and is
 * cut to its complete rows; and any other damage is read or refused in one line naming the file.
 */
class EvaluationLogPropertyTest {
    private static final Feature[] FEATURES = {Feature.FREQUENCY, Feature.WAVELENGTH, Feature.AMPLITUDE, Feature.SPEED};
    private final Path dir = FileMutations.scratch("evaluations");

    /** A fit's columns and its evaluations, drawn from a seed. */
    private record Fit(List<FreeParameter> params, List<String> terms, List<Evaluator.Evaluation> evals) {
        static Fit of(long seed) {
            Random r = new Random(seed);
            List<FreeParameter> params = new ArrayList<>();
            for (int i = 1 + r.nextInt(4); i > 0; i--) {
                params.add(new FreeParameter("cpg.p" + i, 0, 10, false, false));
            }
            List<String> terms = new ArrayList<>();
            for (int i = 1 + r.nextInt(3); i > 0; i--) {
                terms.add("target " + i + ":" + FEATURES[i].shortName());
            }
            List<Evaluator.Evaluation> evals = new ArrayList<>();
            for (int n = r.nextInt(21); n > 0; n--) {
                double[] u = new double[params.size()];
                Map<String, Double> values = new LinkedHashMap<>();
                for (int d = 0; d < u.length; d++) {
                    u[d] = r.nextInt(10) == 0 ? -r.nextDouble() * 1e-300 : r.nextDouble();
                    values.put(params.get(d).key(), 10 * u[d]);
                }
                boolean failed = r.nextInt(4) == 0;
                List<Objective.Term> t = new ArrayList<>();
                for (int i = 0; i < terms.size(); i++) {
                    if (r.nextBoolean()) {
                        t.add(new Objective.Term("target " + (terms.size() - i), FEATURES[terms.size() - i], 1, r.nextDouble()));
                    }
                }
                String reason = failed ? List.of("diverged at t = 1.5 s", "a, \"b\"\nc\r\nµm", ",", "\"").get(r.nextInt(4)) : null;
                evals.add(new Evaluator.Evaluation(u, values, reason,
                        new Objective.Score(failed ? Objective.FAILED : r.nextDouble() * Math.pow(10, r.nextInt(9)), t),
                        List.of()));
            }
            return new Fit(params, terms, evals);
        }

        EvaluationLog log(Path file) {
            return new EvaluationLog(file, params, terms);
        }

        Path write(Path file) throws Exception {
            Files.deleteIfExists(file);
            try (EvaluationLog log = log(file)) {
                log.open();
                log.append(evals, terms);
            }
            return file;
        }
    }

    @Property(tries = 300)
    void aWrittenLogReadsBackAsTheSamePointsAndObjectives(@ForAll long seed) throws Exception {
        Fit fit = Fit.of(seed);
        Path f = fit.write(dir.resolve("evaluations.csv"));
        List<EvaluationLog.Row> back = fit.log(f).readBack();
        assertEquals(fit.evals().size(), back.size());
        for (int i = 0; i < back.size(); i++) {
            assertArrayEquals(fit.evals().get(i).point(), back.get(i).point());
            assertEquals(fit.evals().get(i).score().value(), back.get(i).objective());
        }
    }

    @Property(tries = 300)
    void aLogCutInItsLastRowLosesThatRowOnly(@ForAll long seed, @ForAll @IntRange(min = 1, max = 10_000) int cut)
            throws Exception {
        Fit fit = Fit.of(seed);
        Path f = fit.write(dir.resolve("evaluations.csv"));
        byte[] whole = Files.readAllBytes(f);
        int lastRow = lastLineStart(whole);
        int at = lastRow + cut % (whole.length - lastRow);
        Files.write(f, Arrays.copyOf(whole, at));
        List<EvaluationLog.Row> back = fit.log(f).readBack();
        assertEquals(Math.max(0, fit.evals().size() - 1), back.size());
        assertArrayEquals(Arrays.copyOf(whole, lastRow), Files.readAllBytes(f), "cut to the complete rows");
    }

    private static int lastLineStart(byte[] b) {
        int i = b.length - 2;
        while (i >= 0 && b[i] != '\n') {
            i--;
        }
        return i + 1;
    }

    @Property(tries = 1000)
    void aDamagedLogIsReadOrRefusedInOneLineNamingIt(@ForAll long seed) throws Exception {
        Fit fit = Fit.of(seed);
        Path f = fit.write(dir.resolve("damaged.csv"));
        FileMutations.Mutant m = FileMutations.mutate(Files.readAllBytes(f), seed);
        Files.write(f, m.bytes());
        FileMutations.assertReadsOrRefuses(f, m.description(), () -> fit.log(f).readBack());
    }
}
