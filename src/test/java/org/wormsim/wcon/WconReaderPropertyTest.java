package org.wormsim.wcon;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.BooleanNode;
import com.fasterxml.jackson.databind.node.DecimalNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.IntNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.LongNode;
import com.fasterxml.jackson.databind.node.NullNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;
import java.math.BigDecimal;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.stream.Stream;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.wormsim.base.Json;
import org.wormsim.io.FileMutations;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.LengthUnit;
import org.wormsim.skeleton.SkeletonFrame;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.skeleton.Spine;

/**
 * WCON files ({@code .wcon} and {@code .wcon.zip}) of random series, centre lines of 2–30 points
 * or centroids, µm or px, with frames of every status; and the test files under
 * src/test/resources/wcon. A written file reads back as the same frames, and any damage to a
 * written or a test file (its bytes, or one JSON value replaced by an odd one) is read or refused
 * in one line naming the file.
 */
class WconReaderPropertyTest {
    private static final Path RESOURCES = Path.of("src", "test", "resources", "wcon");

    @Property(tries = 300)
    void aWrittenWconFileReadsBackAsTheSameFrames(@ForAll("series") SkeletonSeries s, @ForAll boolean zip)
            throws Exception {
        Path f = FileMutations.scratch("wcon-round-trip").resolve(Wcon.fileName("worm", zip));
        Wcon.write(f, s, Wcon.Head.L);
        SkeletonSeries back = WconReader.read(f);
        assertEquals(s.frames(), back.frames());
        assertEquals(List.of(s.unit(), s.points(), s.fps(), s.segmentation()),
                List.of(back.unit(), back.points(), back.fps(), back.segmentation()));
    }

    @Property(tries = 500)
    void aDamagedWrittenWconFileIsReadOrRefusedInOneLineNamingIt(@ForAll("series") SkeletonSeries s, @ForAll boolean zip,
            @ForAll long seed) throws Exception {
        Path dir = FileMutations.scratch("wcon-damaged");
        Path written = dir.resolve(Wcon.fileName("written", zip));
        Wcon.write(written, s, Wcon.Head.L);
        FileMutations.Mutant m = FileMutations.mutate(Files.readAllBytes(written), seed);
        Path f = dir.resolve(Wcon.fileName("damaged", zip));
        Files.write(f, m.bytes());
        FileMutations.assertReadsOrRefuses(f, m.description(), () -> WconReader.readAll(f));
    }

    @Property(tries = 500)
    void aDamagedTestWconFileIsReadOrRefusedInOneLineNamingIt(@ForAll("testFiles") Path source, @ForAll long seed)
            throws Exception {
        FileMutations.Mutant m = FileMutations.mutate(Files.readAllBytes(source), seed);
        String name = source.getFileName().toString();
        Path f = FileMutations.scratch("wcon-test-files/" + name.substring(0, name.length() - 5)).resolve(name);
        Files.write(f, m.bytes());
        FileMutations.assertReadsOrRefuses(f, m.description() + " of " + source, () -> WconReader.readAll(f));
    }

    @Property(tries = 500)
    void aTestWconFileWithOneValueReplacedIsReadOrRefusedInOneLineNamingIt(@ForAll("jsonTestFiles") Path source,
            @ForAll long seed) throws Exception {
        Random r = new Random(seed);
        JsonNode root = Json.mapper().readTree(source.toFile());
        List<JsonNode> containers = new ArrayList<>();
        collect(root, containers);
        JsonNode parent = containers.get(r.nextInt(containers.size()));
        JsonNode value = ODD_VALUES.get(r.nextInt(ODD_VALUES.size()));
        String what;
        if (parent instanceof ObjectNode o && o.size() > 0) {
            List<String> keys = new ArrayList<>();
            o.fieldNames().forEachRemaining(keys::add);
            what = keys.get(r.nextInt(keys.size()));
            o.set(what, value);
        } else if (parent instanceof ArrayNode a && a.size() > 0) {
            int i = r.nextInt(a.size());
            a.set(i, value);
            what = "[" + i + "]";
        } else {
            what = "nothing";
        }
        String name = source.getFileName().toString();
        Path f = FileMutations.scratch("wcon-values/" + name.substring(0, name.length() - 5)).resolve(name);
        Files.writeString(f, Json.mapper().writeValueAsString(root));
        FileMutations.assertReadsOrRefuses(f, what + " := " + value + " in " + source, () -> WconReader.readAll(f));
    }

    private static final List<JsonNode> ODD_VALUES = List.of(NullNode.getInstance(), TextNode.valueOf(""),
            TextNode.valueOf("x"), TextNode.valueOf("\u0000/../\n"), IntNode.valueOf(-1), IntNode.valueOf(0),
            DecimalNode.valueOf(new BigDecimal("1e400")), DecimalNode.valueOf(new BigDecimal("-1e400")),
            DoubleNode.valueOf(1e308), BooleanNode.TRUE, JsonNodeFactory.instance.arrayNode(),
            JsonNodeFactory.instance.objectNode(), JsonNodeFactory.instance.arrayNode().add(1).add("L").addNull(),
            LongNode.valueOf(Long.MAX_VALUE));

    private static void collect(JsonNode n, List<JsonNode> out) {
        if (n.isContainerNode()) {
            out.add(n);
            n.elements().forEachRemaining(c -> collect(c, out));
        }
    }

    @Provide
    Arbitrary<Path> jsonTestFiles() throws Exception {
        return testFiles().filter(p -> {
            try {
                Json.mapper().readTree(p.toFile());
                return true;
            } catch (java.io.IOException e) {
                return false;
            }
        });
    }

    @Provide
    Arbitrary<Path> testFiles() throws Exception {
        List<Path> files = new ArrayList<>();
        for (Path d : List.of(RESOURCES, RESOURCES.resolve("broken"))) {
            try (Stream<Path> s = Files.list(d)) {
                s.filter(p -> p.getFileName().toString().endsWith(".wcon")).sorted().forEach(files::add);
            }
        }
        return Arbitraries.of(files);
    }

    @Provide
    Arbitrary<SkeletonSeries> series() {
        return Combinators.combine(Arbitraries.of(LengthUnit.class), Arbitraries.integers().between(1, 30),
                Arbitraries.doubles().between(0.5, 500), Arbitraries.longs()).as((unit, points, fps, seed) ->
                        new SkeletonSeries(unit, points, fps, points == 1 ? "centroid" : "table1",
                                Map.of("source", "property test"), frames(points, fps, seed)));
    }

    /** 1–15 frames from 0, increasing indices, the first with a skeleton, others of any status. */
    private static List<SkeletonFrame> frames(int points, double fps, long seed) {
        Random r = new Random(seed);
        List<SkeletonFrame> out = new ArrayList<>();
        int index = r.nextInt(1000);
        for (int n = 1 + r.nextInt(15); n > 0; n--) {
            double t = index / fps;
            FrameStatus[] other = {FrameStatus.NO_WORM, FrameStatus.LOOP, FrameStatus.TOO_SHORT, FrameStatus.TOUCHES_BORDER,
                FrameStatus.DECODE_ERROR, FrameStatus.HEAD_UNKNOWN};
            if (!out.isEmpty() && r.nextInt(3) == 0) {
                out.add(new SkeletonFrame(index, t, other[r.nextInt(other.length)], null));
            } else {
                double[] xy = new double[2 * points];
                for (int i = 0; i < xy.length; i++) {
                    xy[i] = (r.nextDouble() - 0.5) * Math.pow(10, r.nextInt(7));
                }
                out.add(SkeletonFrame.ok(index, t, Spine.of(xy)));
            }
            index += 1 + r.nextInt(3);
        }
        return out;
    }
}
