package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.BiConsumer;
import java.util.function.Function;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.wormsim.Faults;
import org.wormsim.base.Json;
import org.wormsim.base.Box;
import org.wormsim.features.SyntheticWorm;
import org.wormsim.io.CentreLineFile;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;

/**
 * The hostile-input campaign, one row per case: a command a user might type against bad input or a
 * real fault (a read-only or full file system), the exit code it must give, a word its one-line
 * answer must name, and what must (not) be left behind. No row may print a stack trace or take
 * longer than {@link #LIMIT}. Faults that need a process of their own (SIGKILL, SIGINT, two
 * writers) are in {@link HostileProcessTest}.
 */
class HostileInputTest {
    /** Longest any row may take: the commands refuse before doing work, or do a few seconds of it. */
    static final Duration LIMIT = Duration.ofSeconds(90);

    private static Path dir;
    private static Faults faults;

    /** What a row runs against: good and broken inputs made once. */
    record Fixture(Path dir) {
        Path run() {
            return dir.resolve("run");
        }

        Path diverged() {
            return dir.resolve("diverged");
        }

        Path body() {
            return dir.resolve("clips/worm" + CentreLineFile.SUFFIX);
        }

        Path clip() {
            return dir.resolve("clip");
        }

        /** A broken input {@code name} under {@code broken/}, its folders made. */
        Path broken(String name) throws IOException {
            Path p = dir.resolve("broken").resolve(name);
            Files.createDirectories(p.getParent());
            return p;
        }

        Path file() {
            return dir.resolve("a-file");
        }

        Path readOnly() {
            return dir.resolve("ro");
        }

        Path full() {
            return dir.resolve("full");
        }

        Path fresh(String name) {
            return dir.resolve("out").resolve(name);
        }
    }

    /** One case: its name, its command line, the exit code, a word the one line names, a check of what is left. */
    record Case(String name, Function<Fixture, List<String>> args, int exit, String names, BiConsumer<Fixture, CliRun> left) {
        @Override
        public String toString() {
            return name;
        }
    }

    @BeforeAll
    static void fixtures(@org.junit.jupiter.api.io.TempDir Path tmp) throws Exception {
        dir = tmp;
        faults = new Faults();
        Fixture f = new Fixture(dir);
        assertEquals(0, CliRun.of("simulate", "--out", f.run().toString(), "--seconds", "3", "--quiet").exit());
        assertEquals(1, CliRun.of("simulate", "--out", f.diverged().toString(), "--seconds", "2", "--quiet", "--set",
                "muscles.cuticleStiffnessNmPerRad=1e-8").exit(), "a cuticle 1000 times an adult's diverges within 2 s");
        JsonNode solver = Json.mapper().readTree(f.diverged().resolve("run.json").toFile()).path("solver");
        assertTrue(solver.path("unconvergedSteps").asLong() <= solver.path("physicsSteps").asLong(),
                "redone steps are counted per physics step, never more than were taken: " + solver);
        Files.writeString(f.file(), "not a folder\n");
        SyntheticWorm worm = new SyntheticWorm(300, 20, 0.6, 0.4);
        List<CentreLineFrame> frames = new ArrayList<>();
        for (int i = 0; i < 40; i++) {
            frames.add(new CentreLineFrame(i, i / 10.0, FrameStatus.OK, worm.at(i / 10.0, SyntheticWorm.uniform(150))));
        }
        CentreLineFile.write(f.body(), new CentreLineRecording("video.avi", 3000, 1000, new Box(0, 0, 3000, 1000), 10,
                Double.NaN, Map.of("analyzer", "test"), frames, null));
        Path clips = f.dir().resolve("clips-one-bad");
        Files.createDirectories(clips);
        Files.copy(f.body(), clips.resolve("b" + CentreLineFile.SUFFIX));
        Files.writeString(clips.resolve("a" + CentreLineFile.SUFFIX), "# wormsim body v1\ngarbage\n");
        assertTrue(read(clips.resolve("b" + CentreLineFile.SUFFIX)).contains("head_tag: none"));
        assertEquals(0, CliRun.of("tag", f.body().toString(), "--auto").exit());
        assertEquals(0, CliRun.of("skeletonize", f.body().toString(), "--out", f.clip().toString()).exit());
        faults.readOnlyFolder(f.readOnly(), f.body());
        List<String> body = Files.readAllLines(f.body());
        String frame = body.stream().filter(l -> l.matches("^[0-9]+ .* ok .*")).skip(5).findFirst().orElseThrow();
        body.add(body.indexOf(frame) + 1, frame);
        Files.write(f.broken("twice" + CentreLineFile.SUFFIX), body);
        Files.write(f.broken("binary.json"), new byte[] {'{', (byte) 0xff, (byte) 0xfe, 0, '}'});
        Files.write(f.broken("binary.skeleton.csv"), new byte[] {(byte) 0xff, (byte) 0xfe, 0, 1, 2, '\n', (byte) 0xc3});
        Files.write(f.broken("huge/0.png"), AnalyzeFrameInputsTest.declaredPng(60000, 60000));
        for (int i = 0; i < 3; i++) {
            javax.imageio.ImageIO.write(new java.awt.image.BufferedImage(1, 1, java.awt.image.BufferedImage.TYPE_BYTE_GRAY),
                    "png", f.broken("dots/" + i + ".png").toFile());
        }
        Files.writeString(f.broken("spec-1e308.json"), "{\"seconds\": 1e308, \"design\": \"grid\", \"parameters\": "
                + "{\"cpg.intervalMs\": [110, 150]}}");
        Files.writeString(f.broken("spec-axis.json"), "{\"seconds\": 1, \"design\": \"grid\", \"parameters\": "
                + "{\"muscles.fMaxNm\": [2.5e-12, 1e308]}}");
        Path fifo = f.broken("pipe.avi");
        assertEquals(0, new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor());
        assertEquals(0, new ProcessBuilder("mkfifo", f.broken("pipe.json").toString()).start().waitFor());
        Path fit = f.dir().resolve("fit");
        assertEquals(0, CliRun.of(fitArgs(fit, "--evaluations", "4")).exit());
        Files.writeString(fit.resolve("evaluations.csv"), "garbage,\u0000,\"unclosed\n1,2\n", java.nio.file.StandardOpenOption.APPEND);
        if (Faults.canMount()) {
            faults.smallFileSystem(f.full(), 96);
        }
    }

    @AfterAll
    static void undoFaults() throws IOException {
        faults.close();
    }

    static Stream<Case> cases() {
        List<Case> c = new ArrayList<>();
        BiConsumer<Fixture, CliRun> nothing = (f, r) -> { };
        // runs that would hang or take hours are refused before the first step
        for (String set : List.of("cpg.intervalMs=1e-300", "cpg.intervalMs=1e-6", "muscles.cuticleStiffnessNmPerRad=1e-5",
                "muscles.fMaxNm=1e-6", "muscles.fMaxNm=1", "muscles.fMaxNm=1e308")) {
            String key = set.substring(0, set.indexOf('='));
            c.add(new Case("simulate --set " + set, f -> List.of("simulate", "--out", f.fresh(key).toString(), "--set", set),
                    2, key, (f, r) -> assertFalse(Files.exists(f.fresh(key)), "no folder for a refused run")));
        }
        for (String set : List.of("..=1", ".=1", "cpg..intervalMs=1", "cpg.intervalMs.=1", "=1", " =1", "cpg. .intervalMs=1")) {
            c.add(new Case("simulate --set " + set, f -> List.of("simulate", "--out", f.fresh("k").toString(), "--set", set),
                    2, set.startsWith("=") ? "--set" : "not a key", nothing));
        }
        c.add(new Case("a run needing more solver steps than a run may take", f -> List.of("simulate", "--out",
                f.fresh("long").toString(), "--seconds", "86400", "--set", "numerics.stepMs=0.5", "--set",
                "numerics.controlIntervalMs=10"), 2, "solver steps", nothing));
        c.add(new Case("simulate --fps 0.01 records one frame", f -> List.of("simulate", "--out", f.fresh("fps").toString(),
                "--fps", "0.01"), 2, "--fps", (f, r) -> assertFalse(Files.exists(f.fresh("fps")))));
        c.add(new Case("simulate --seconds 1e308", f -> List.of("simulate", "--out", f.fresh("s").toString(), "--seconds",
                "1e308"), 2, "--seconds", nothing));
        // outputs that cannot be written
        c.add(new Case("simulate --out a file", f -> List.of("simulate", "--out", f.file().toString(), "--seconds", "1"),
                2, "a-file", (f, r) -> assertTrue(Files.isRegularFile(f.file()))));
        c.add(new Case("simulate --force onto a folder of other files", f -> List.of("simulate", "--out",
                f.dir().resolve("clips").toString(), "--force", "--seconds", "1"), 2, "--force replaces only",
                (f, r) -> assertTrue(Files.exists(f.body()), "the folder's files are kept")));
        c.add(new Case("simulate --out below a file", f -> List.of("simulate", "--out", f.file().resolve("x").toString(),
                "--seconds", "1"), 2, "a-file", nothing));
        c.add(new Case("simulate --out on a read-only file system", f -> List.of("simulate", "--out",
                f.readOnly().resolve("run").toString(), "--seconds", "1"), 2, "ro", nothing));
        for (String cmd : List.of("features", "skeletonize")) {
            Function<Fixture, String> in = cmd.equals("features") ? f -> f.run().toString() : f -> f.body().toString();
            c.add(new Case(cmd + " --out a file", f -> List.of(cmd, in.apply(f), "--out", f.file().toString()), 2, "a-file",
                    (f, r) -> assertTrue(Files.isRegularFile(f.file()))));
            c.add(new Case(cmd + " --out below a file", f -> List.of(cmd, in.apply(f), "--out",
                    f.file().resolve("x").toString()), 2, "a-file", nothing));
            c.add(new Case(cmd + " --out read-only", f -> List.of(cmd, in.apply(f), "--out",
                    f.readOnly().resolve("x").toString()), 2, "ro", nothing));
        }
        c.add(new Case("compare --out a file", f -> List.of("compare", "--sim", f.run().toString(), "--video",
                f.clip().toString(), "--out", f.file().toString()), 2, "a-file", nothing));
        c.add(new Case("compare --out read-only", f -> List.of("compare", "--sim", f.run().toString(), "--video",
                f.clip().toString(), "--out", f.readOnly().resolve("c").toString()), 2, "ro", nothing));
        c.add(new Case("tag a body file on a read-only file system", f -> List.of("tag",
                f.readOnly().resolve(f.body().getFileName()).toString(), "--auto"), 2, "ro", nothing));
        c.add(new Case("tag --head NaN,NaN", f -> List.of("tag", f.body().toString(), "--head", "NaN,NaN"), 2, "--head",
                nothing));
        // incomplete results are not taken for complete ones
        c.add(new Case("features of a diverged run", f -> List.of("features", f.diverged().toString(), "--out",
                f.fresh("fd").toString()), 2, "did not complete", (f, r) -> assertFalse(Files.exists(f.fresh("fd")))));
        c.add(new Case("compare with a diverged run", f -> List.of("compare", "--sim", f.diverged().toString(), "--video",
                f.clip().toString(), "--out", f.fresh("cd").toString()), 2, "did not complete", nothing));
        c.add(new Case("a run that never bends is not complete", f -> List.of("simulate", "--out",
                f.fresh("still").toString(), "--seconds", "4", "--quiet", "--set", "muscles.fMaxNm=1e-16"), 1, "never bent",
                (f, r) -> assertTrue(read(f.fresh("still").resolve("run.json")).contains("\"complete\" : false"))));
        c.add(new Case("features of a diverged run's skeleton file, named", f -> List.of("features",
                f.diverged().resolve("worm.skeleton.csv").toString(), "--out", f.fresh("fdf").toString()), 0, "",
                (f, r) -> assertTrue(Files.exists(f.fresh("fdf")))));
        c.add(new Case("a run shorter than a CPG period is not judged by its bend", f -> List.of("simulate", "--out",
                f.fresh("short").toString(), "--seconds", "0.1", "--quiet"), 0, "",
                (f, r) -> assertTrue(read(f.fresh("short").resolve("run.json")).contains("\"complete\" : true"))));
        c.add(new Case("skeletonize --uniform 1000000", f -> List.of("skeletonize", f.body().toString(), "--uniform",
                "1000000", "--out", f.fresh("u").toString()), 2, "--uniform", nothing));
        c.add(new Case("fit --minutes -1", f -> List.of("fit", "--target", "data/targets/n2-forward-speed.json", "--minutes", "-1", "--out", f.fresh("fit").toString()), 2,
                "--minutes", nothing));
        // broken formats and images name the file and the line or size
        c.add(new Case("skeletonize a body file with a frame twice", f -> List.of("skeletonize",
                f.dir().resolve("broken/twice" + CentreLineFile.SUFFIX).toString(), "--out", f.fresh("tw").toString()), 2,
                "appears twice", nothing));
        c.add(new Case("features of a binary file named as a skeleton file", f -> List.of("features",
                f.dir().resolve("broken/binary.skeleton.csv").toString(), "--out", f.fresh("bin").toString()), 2,
                "not a text file", nothing));
        for (String cmd : List.of("simulate --config", "sweep", "fit --target")) {
            c.add(new Case(cmd + " a binary file", f -> Stream.concat(Stream.of(cmd.split(" ")), Stream.of(
                    f.dir().resolve("broken/binary.json").toString(), "--out", f.fresh("binary").toString())).toList(), 2,
                    "binary.json: cannot read: not a UTF-8 text file", nothing));
        }
        // a named pipe would block a reader for ever
        for (String cmd : List.of("analyze", "features", "tag", "simulate --config", "sweep", "fit --target")) {
            String pipe = cmd.equals("analyze") || cmd.equals("features") || cmd.equals("tag") ? "pipe.avi" : "pipe.json";
            c.add(new Case(cmd + " a named pipe", f -> Stream.concat(Stream.of(cmd.split(" ")), Stream.concat(
                    Stream.of(f.dir().resolve("broken/" + pipe).toString()), cmd.equals("tag") ? Stream.of("--auto")
                    : Stream.of("--out", f.fresh("pipe").toString()))).toList(), 2, "not a regular file or folder", nothing));
        }
        c.add(new Case("analyze a PNG declaring 60000x60000", f -> List.of("analyze", f.dir().resolve("broken/huge").toString(),
                "--fps", "10", "--out", f.fresh("huge").toString()), 2, "60000x60000", nothing));
        c.add(new Case("analyze a folder of 1x1 PNGs", f -> List.of("analyze", f.dir().resolve("broken/dots").toString(),
                "--fps", "10", "--out", f.fresh("dots").toString()), 2, "1x1", nothing));
        c.add(new Case("fit --resume on a ledger with garbage appended", f -> List.of(fitArgs(f.dir().resolve("fit"),
                "--evaluations", "8", "--resume")), 2, "evaluations.csv", nothing));
        // batches: one bad item does not stop the others, and nothing is written for a spec that cannot run
        c.add(new Case("tag FOLDER --auto with one unreadable body file", f -> List.of("tag",
                f.dir().resolve("clips-one-bad").toString(), "--auto"), 1, "a" + CentreLineFile.SUFFIX,
                (f, r) -> assertTrue(read(f.dir().resolve("clips-one-bad/b" + CentreLineFile.SUFFIX)).contains("head_tag: ")
                        && !read(f.dir().resolve("clips-one-bad/b" + CentreLineFile.SUFFIX)).contains("head_tag: none"),
                        "the readable clip is tagged")));
        for (String spec : List.of("spec-1e308.json", "spec-axis.json")) {
            c.add(new Case("sweep " + spec, f -> List.of("sweep", f.dir().resolve("broken/" + spec).toString(), "--out",
                    f.fresh(spec).toString()), 2, spec, (f, r) -> assertFalse(Files.exists(f.fresh(spec)),
                    "no sweep folder for a spec that cannot run")));
        }
        for (String cmd : List.of("experiment cpg-timing", "sweep docs/examples/sweep-8.json", "bench fit")) {
            for (String n : List.of("0", "100000")) {
                c.add(new Case(cmd + " --threads " + n, f -> Stream.concat(Stream.of(cmd.split(" ")), Stream.concat(
                        Stream.of("--threads", n), cmd.startsWith("bench") ? Stream.empty()
                        : Stream.of("--out", f.fresh("threads").toString()))).toList(), 2, "--threads", nothing));
            }
        }
        for (String fps : List.of("401", "1e9")) {
            c.add(new Case("bench fit --fps " + fps, f -> List.of("bench", "fit", "--runs", "1", "--fps", fps), 2, "frame",
                    nothing));
        }
        c.add(new Case("bench render --frames 1e9", f -> List.of("bench", "render", "--frames", "1000000000"), 2, "--frames",
                nothing));
        c.add(new Case("render --fps 1e9", f -> List.of("render", "--seconds", "1", "--fps", "1e9", "--out",
                f.fresh("r.mkv").toString()), 2, "--fps", (f, r) -> assertFalse(Files.exists(f.fresh("r.mkv")))));
        c.add(new Case("render --seconds 1e308", f -> List.of("render", "--seconds", "1e308", "--out",
                f.fresh("r.mkv").toString()), 2, "--seconds", nothing));
        if (Faults.canMount()) {
            c.add(new Case("simulate onto a full disk", f -> List.of("simulate", "--out", f.full().resolve("run").toString(),
                    "--seconds", "30", "--quiet"), 2, "no space left on device", (f, r) -> {
                        assertTrue(r.err().contains(f.full().resolve("run") + "/"), "names the file it was writing: " + r.err());
                        assertEquals(List.of(), list(f.full()), "a full disk leaves neither the folder nor its staging folder");
                    }));
            c.add(new Case("experiment onto a full disk", f -> List.of("experiment", "cpg-timing", "--seconds", "3",
                    "--warmup", "1", "--out", f.full().resolve("e").toString()), 2, "no space left on device",
                    (f, r) -> assertEquals(List.of(), list(f.full()), "no folder, no staging folder")));
        }
        return c.stream();
    }

    /** A small fit of one free parameter into {@code out}. */
    static String[] fitArgs(Path out, String... extra) {
        return Stream.concat(Stream.of("fit", "--target", "data/targets/n2-forward-speed.json", "--out", out.toString(),
                "--no-default-free", "--free", "cpg.intervalMs=80:200", "--seconds", "3", "--warmup", "1", "--threads", "1"),
                Stream.of(extra)).toArray(String[]::new);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void answersInOneLineAndLeavesNothingThatLooksComplete(Case c) {
        Fixture f = new Fixture(dir);
        CliRun r = assertTimeoutPreemptively(LIMIT, () -> CliRun.of(c.args().apply(f).toArray(String[]::new)));
        assertEquals(c.exit(), r.exit(), () -> c + ": " + r.err());
        assertFalse(r.err().contains("\tat ") || r.err().contains("internal error"), () -> c + " printed a trace: " + r.err());
        List<String> lines = r.err().lines().filter(l -> l.startsWith("wormsim: ") && !l.contains("warning")).toList();
        if (c.exit() == 0) {
            assertEquals(List.of(), lines, () -> c + ": no error");
            c.left().accept(f, r);
            return;
        }
        assertEquals(1, lines.size(), () -> c + ": one line, got " + r.err());
        assertTrue(lines.get(0).contains(c.names()), () -> c + ": the line names " + c.names() + ": " + lines.get(0));
        c.left().accept(f, r);
    }

    static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    static List<Path> list(Path p) {
        try (Stream<Path> s = Files.list(p)) {
            return s.toList();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
