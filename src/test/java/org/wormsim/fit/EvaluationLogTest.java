package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.InputException;

/** {@code fit --resume} reads the ledger back: a torn last line is dropped, garbage anywhere is refused naming its line. */
class EvaluationLogTest {
    @TempDir
    Path dir;

    private Path log() throws Exception {
        Path f = dir.resolve("evaluations.csv");
        List<FreeParameter> p = List.of(new FreeParameter("cpg.intervalMs", 80, 200, false, false));
        try (EvaluationLog log = new EvaluationLog(f, p, List.of("lit:freq"))) {
            log.open();
            for (double u : new double[] {0.25, 0.5}) {
                log.append(List.of(new Evaluator.Evaluation(new double[] {u}, Map.of("cpg.intervalMs", 80 + 120 * u), null,
                        new Objective.Score(u, List.of()), List.of())), List.of("lit:freq"));
            }
        }
        return f;
    }

    private List<EvaluationLog.Row> readBack(Path f) throws Exception {
        return new EvaluationLog(f, List.of(new FreeParameter("cpg.intervalMs", 80, 200, false, false)), List.of("lit:freq"))
                .readBack();
    }

    @Test
    void aTornLastLineIsDroppedAndCutFromTheFile() throws Exception {
        Path f = log();
        String whole = Files.readString(f);
        Files.writeString(f, whole + "3,0.7");
        assertEquals(2, readBack(f).size());
        assertEquals(whole, Files.readString(f));
    }

    @Test
    void garbageAppendedOrInsideIsRefusedNamingTheLine() throws Exception {
        Path f = log();
        String whole = Files.readString(f);
        Files.writeString(f, whole + "garbage\n");
        assertEquals(f + ": line 4: 1 cells, the header has 11 (only a torn last line, from a fit killed while writing it,"
                + " is dropped; mend the line or drop --resume)", assertThrows(InputException.class, () -> readBack(f)).getMessage());
        Files.writeString(f, whole + "\u0001\u0002binary");
        assertEquals(f + ": line 4: garbage after the last row (only a torn last line, from a fit killed while writing it,"
                + " is dropped; mend the line or drop --resume)", assertThrows(InputException.class, () -> readBack(f)).getMessage());
        Files.writeString(f, whole.replace("\n2,0.5,", "\n2,NaN,"));
        assertEquals(f + ": line 3: u_cpg.intervalMs 'NaN' is not a finite number (only a torn last line, from a fit killed"
                + " while writing it, is dropped; mend the line or drop --resume)",
                assertThrows(InputException.class, () -> readBack(f)).getMessage());
        Files.write(f, new byte[] {'e', 'v', (byte) 0xc3, '\n'});
        assertEquals(f + ": not a text file (invalid UTF-8 on line 1, byte 2)",
                assertThrows(InputException.class, () -> readBack(f)).getMessage());
    }
}
