package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.concurrent.Callable;
import org.wormsim.base.UserException;

/**
 * Damage done to a valid file for the readers' property tests: one to three of truncation, byte
 * flips, insertions and deletions, a duplicated, dropped or swapped line, a number replaced by
 * NaN, Infinity or a huge value, binary garbage and invalid UTF-8, or an empty file; and the
 * check that a reader either reads the result or refuses it with a one-line user error naming the
 * file, quickly.
 */
public final class FileMutations {
    private static final String[] NUMBERS = {"NaN", "Infinity", "-Infinity", "1e999", "-1e999", "1e308", "-0",
        "99999999999999999999", "0x1p3", "1d", "", "+1", "2147483648", "-1", "1e-999", " 1"};

    private FileMutations() {
    }

    /** A mutated copy of a file and what was done to it. */
    public record Mutant(byte[] bytes, String description) {
    }

    /** One to three mutations of {@code original}, drawn from {@code seed}. */
    public static Mutant mutate(byte[] original, long seed) {
        Random r = new Random(seed);
        byte[] b = original;
        List<String> done = new ArrayList<>();
        for (int k = 1 + r.nextInt(3); k > 0; k--) {
            int kind = r.nextInt(12);
            done.add(kindName(kind));
            b = apply(kind, b, r);
        }
        return new Mutant(b, String.join(", ", done));
    }

    private static String kindName(int kind) {
        return List.of("truncate", "flip byte", "insert bytes", "delete bytes", "duplicate line", "drop line", "swap lines",
                "odd number", "binary garbage", "invalid UTF-8", "empty file", "line end CR").get(kind);
    }

    private static byte[] apply(int kind, byte[] b, Random r) {
        int at = r.nextInt(b.length + 1);
        switch (kind) {
            case 0:
                return Arrays.copyOf(b, at);
            case 1:
                if (b.length == 0) {
                    return b;
                }
                byte[] f = b.clone();
                f[Math.min(at, b.length - 1)] = (byte) r.nextInt(256);
                return f;
            case 2:
                return splice(b, at, at, printable(r, 1 + r.nextInt(8)));
            case 3:
                return splice(b, at, Math.min(b.length, at + 1 + r.nextInt(16)), new byte[0]);
            case 7:
                return oddNumber(b, r);
            case 8:
                byte[] g = new byte[1 + r.nextInt(64)];
                r.nextBytes(g);
                return splice(b, at, at, g);
            case 9:
                byte[][] bad = {{(byte) 0xc3, 0x28}, {(byte) 0xff}, {(byte) 0xe2, (byte) 0x82}, {(byte) 0xed, (byte) 0xa0,
                    (byte) 0x80}, {(byte) 0xc0, (byte) 0xaf}};
                return splice(b, at, at, bad[r.nextInt(bad.length)]);
            case 10:
                return new byte[0];
            case 11:
                return splice(b, at, at, new byte[] {'\r'});
            default:
                return lines(kind, b, r);
        }
    }

    /** Duplicates (4), drops (5) or swaps (6) lines. */
    private static byte[] lines(int kind, byte[] b, Random r) {
        List<String> lines = new ArrayList<>(Arrays.asList(new String(b, StandardCharsets.ISO_8859_1).split("\n", -1)));
        int i = r.nextInt(lines.size());
        int j = r.nextInt(lines.size());
        if (kind == 4) {
            lines.add(j, lines.get(i));
        } else if (kind == 5) {
            lines.remove(i);
        } else {
            String s = lines.get(i);
            lines.set(i, lines.get(j));
            lines.set(j, s);
        }
        return String.join("\n", lines).getBytes(StandardCharsets.ISO_8859_1);
    }

    /** One number of the file replaced by an awkward one. */
    private static byte[] oddNumber(byte[] b, Random r) {
        String s = new String(b, StandardCharsets.ISO_8859_1);
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?").matcher(s);
        List<int[]> spans = new ArrayList<>();
        while (m.find()) {
            spans.add(new int[] {m.start(), m.end()});
        }
        if (spans.isEmpty()) {
            return b;
        }
        int[] sp = spans.get(r.nextInt(spans.size()));
        return splice(b, sp[0], sp[1], NUMBERS[r.nextInt(NUMBERS.length)].getBytes(StandardCharsets.ISO_8859_1));
    }

    private static byte[] printable(Random r, int n) {
        String chars = " ,.:-#\n0123456789eE\"[]{}xyokNa";
        byte[] out = new byte[n];
        for (int i = 0; i < n; i++) {
            out[i] = (byte) chars.charAt(r.nextInt(chars.length()));
        }
        return out;
    }

    private static byte[] splice(byte[] b, int from, int to, byte[] insert) {
        byte[] out = new byte[b.length - (to - from) + insert.length];
        System.arraycopy(b, 0, out, 0, from);
        System.arraycopy(insert, 0, out, from, insert.length);
        System.arraycopy(b, to, out, from + insert.length, b.length - to);
        return out;
    }

    /** A folder under target/ for one property's files, made once; its files are overwritten by each try. */
    public static Path scratch(String name) {
        Path dir = Path.of("target", "property-files", name);
        try {
            return Files.createDirectories(dir);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /**
     * Runs {@code read} on {@code file} within 5 s and asserts that it returns or throws a
     * {@link UserException} whose message is one line naming the file; anything else fails with
     * the stack trace and {@code what} (the mutation).
     */
    public static void assertReadsOrRefuses(Path file, String what, Callable<?> read) {
        Throwable[] thrown = new Throwable[1];
        Thread reader = new Thread(() -> {
            try {
                read.call();
            } catch (Throwable t) {
                thrown[0] = t;
            }
        }, "property-read");
        reader.setDaemon(true);
        reader.start();
        try {
            reader.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        if (reader.isAlive()) {
            reader.interrupt();
            fail("still reading after 5 s (" + what + ")");
        }
        if (thrown[0] instanceof UserException e) {
            String m = e.getMessage();
            assertFalse(m.contains("\n") || m.contains("\r"), "not one line (" + what + "): " + m);
            assertTrue(m.contains(file.toString()), "does not name the file (" + what + "): " + m);
        } else if (thrown[0] != null) {
            StringWriter trace = new StringWriter();
            thrown[0].printStackTrace(new PrintWriter(trace));
            fail("not a user error (" + what + "): " + trace);
        }
    }
}
