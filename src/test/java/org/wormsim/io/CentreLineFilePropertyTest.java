package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.wormsim.base.Box;
import org.wormsim.skeleton.CentreLineFrame;
import org.wormsim.skeleton.CentreLineRecording;
import org.wormsim.skeleton.FrameStatus;
import org.wormsim.skeleton.HeadTag;
import org.wormsim.skeleton.Spine;

/**
 * Centre-line files ({@code NAME.body.txt}) of random clips: header values, head tags, frames of
 * every status in increasing order with paths, stage positions and end widths. A written file
 * reads back as the same recording, and any damage to it is read or refused in one line naming
 * the file.
 */
class CentreLineFilePropertyTest {
    private final Path dir = FileMutations.scratch("centre-line");

    @Property(tries = 500)
    void aWrittenCentreLineFileReadsBackAsTheSameRecording(@ForAll("recordings") CentreLineRecording r) throws Exception {
        Path f = dir.resolve("clip.body.txt");
        CentreLineFile.write(f, r);
        assertEquals(r, CentreLineFile.read(f));
    }

    @Property(tries = 1000)
    void aDamagedCentreLineFileIsReadOrRefusedInOneLineNamingIt(@ForAll("recordings") CentreLineRecording r,
            @ForAll long seed) throws Exception {
        FileMutations.Mutant m = FileMutations.mutate(CentreLineFile.format(r).getBytes(StandardCharsets.UTF_8), seed);
        Path f = dir.resolve("damaged.body.txt");
        Files.write(f, m.bytes());
        FileMutations.assertReadsOrRefuses(f, m.description(), () -> CentreLineFile.read(f));
    }

    /** Numbers that a file writes exactly with {@code decimals} decimals. */
    private static Arbitrary<Double> exact(int decimals, int maxUnits) {
        double scale = Math.pow(10, decimals);
        return Arbitraries.integers().between(-maxUnits, maxUnits).map(k -> k / scale);
    }

    @Provide
    Arbitrary<CentreLineRecording> recordings() {
        Arbitrary<String> source = Arbitraries.strings().withChars("abcXYZ019/._- µ").ofMinLength(1).ofMaxLength(30)
                .map(String::trim).filter(s -> !s.isEmpty());
        Arbitrary<Box> roi = Combinators.combine(Arbitraries.integers().between(0, 2000), Arbitraries.integers().between(0, 2000),
                Arbitraries.integers().between(1, 2000), Arbitraries.integers().between(1, 2000)).as(Box::new);
        Arbitrary<Double> fps = Arbitraries.doubles().between(0.5, 500);
        Arbitrary<Double> umPerPx = Arbitraries.oneOf(Arbitraries.just(Double.NaN), Arbitraries.doubles().between(0.01, 50));
        Arbitrary<Map<String, String>> prov = Arbitraries.maps(
                Arbitraries.strings().withCharRange('a', 'z').withChars('_').ofMinLength(1).ofMaxLength(10)
                        .filter(k -> !List.of("source", "frame_size", "roi", "fps", "um_per_px", "unit", "head_tag").contains(k)),
                Arbitraries.strings().withChars("abc {}\":,=…1").ofMaxLength(20).map(String::trim)).ofMaxSize(3)
                .map(LinkedHashMap::new);
        Arbitrary<HeadTag> tag = Combinators.combine(Arbitraries.integers().between(0, 10_000), Arbitraries.doubles(),
                Arbitraries.doubles(), Arbitraries.of(HeadTag.Source.class), Arbitraries.doubles().between(0, 1))
                .as(HeadTag::new).injectNull(0.3);
        return Combinators.combine(source, Arbitraries.integers().between(1, 4000), Arbitraries.integers().between(1, 4000),
                roi, fps, umPerPx, prov, Combinators.combine(tag, frames()).as((t, f) -> new Object[] {t, f}))
                .as((s, w, h, box, rate, um, p, tf) -> new CentreLineRecording(s, w, h, box, rate, um, p,
                        framesOf(tf[1]), (HeadTag) tf[0]));
    }

    /** A path from thousandths of a pixel, pairs of them (an odd last one dropped). */
    static Spine spine(int[] thousandths) {
        double[] xy = new double[thousandths.length & ~1];
        for (int i = 0; i < xy.length; i++) {
            xy[i] = thousandths[i] / 1000.0;
        }
        return Spine.of(xy);
    }

    @SuppressWarnings("unchecked")
    private static List<CentreLineFrame> framesOf(Object o) {
        return (List<CentreLineFrame>) o;
    }

    /** 0–15 frames, increasing indices, a mix of ok and other statuses, with or without stage and widths. */
    private static Arbitrary<List<CentreLineFrame>> frames() {
        Arbitrary<Spine> path = Arbitraries.integers().between(-5_000_000, 5_000_000).array(int[].class).ofMinSize(2)
                .ofMaxSize(30).map(CentreLineFilePropertyTest::spine);
        Arbitrary<FrameStatus> status = Arbitraries.of(FrameStatus.class);
        Arbitrary<double[]> stage = Combinators.combine(exact(3, 9_000_000), exact(3, 9_000_000)).as((x, y) -> new double[] {x, y})
                .injectNull(0.2);
        Arbitrary<double[]> widths = Combinators.combine(exact(2, 10_000), exact(2, 10_000))
                .as((a, b) -> new double[] {Math.abs(a), Math.abs(b)}).injectNull(0.2);
        Arbitrary<Object[]> frame = Combinators.combine(Arbitraries.integers().between(1, 3), status, path, stage, widths)
                .as((step, st, p, s, w) -> new Object[] {step, st, p, s, w});
        return Combinators.combine(frame.list().ofMaxSize(15), Arbitraries.integers().between(0, 100_000),
                Arbitraries.of(true, false), Arbitraries.of(true, false)).as((list, start, withStage, withWidths) -> {
                    List<CentreLineFrame> out = new ArrayList<>();
                    int index = start;
                    for (Object[] o : list) {
                        index += (Integer) o[0];
                        FrameStatus st = (FrameStatus) o[1];
                        double t = Math.round(index / 32.0 * 1e6) / 1e6;
                        CentreLineFrame f = st == FrameStatus.OK ? CentreLineFrame.of(index, t, (Spine) o[2])
                                : CentreLineFrame.without(index, t, st);
                        double[] s = (double[]) o[3];
                        double[] w = (double[]) o[4];
                        if (withStage && s != null) {
                            f = f.withStage(s[0], s[1]);
                        }
                        if (withWidths && w != null && f.ok()) {
                            f = f.withEndWidths(w[0], w[1]);
                        }
                        out.add(f);
                    }
                    return out;
                });
    }
}
