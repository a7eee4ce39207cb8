package org.wormsim.clip;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.wormsim.video.VideoSink;

/**
 * Native memory is released every frame: a 10 000-frame clip (160×120, a dark worm-shaped band
 * sweeping over a textured field, MJPEG) analysed in a child JVM whose heap is fixed and touched
 * up front (-Xms = -Xmx, AlwaysPreTouch), so its resident memory can only grow by what is not
 * freed outside the heap. After the first 1 000 frames (JIT, native libraries, buffers settled)
 * it stays within 10 % of its value there: the acceptance limit. A leak of one 160×120
 * Mat a frame would add ≈ 170 MB over the remaining 9 000 frames. Both the single-worm path and the
 * plate path (the default: regions, tracker, each worm's own pipeline, files written) are measured.
 * The heap is large enough to hold the clip's centre lines and to write them (docs/ANALYZER.md,
 * "Threads and memory").
 */
class LongClipMemoryTest {
    static final int FRAMES = 10_000;

    private static byte[] frame(int i) {
        byte[] g = new byte[160 * 120];
        double phase = 2 * Math.PI * i / 50.0;
        for (int y = 0; y < 120; y++) {
            for (int x = 0; x < 160; x++) {
                double centre = 60 + 12 * Math.sin(x / 14.0 - phase);
                boolean worm = x >= 30 && x < 130 && Math.abs(y - centre) < 3;
                g[y * 160 + x] = (byte) (worm ? 50 : 190 + ((x * 7 + y * 13) % 11));
            }
        }
        return g;
    }

    @ParameterizedTest(name = "{0} path")
    @ValueSource(strings = {"single", "plate"})
    void residentMemoryStaysFlatOverTenThousandFrames(String path, @TempDir Path dir) throws Exception {
        Path clip = dir.resolve("long.avi");
        byte[][] cycle = new byte[50][];
        for (int i = 0; i < cycle.length; i++) {
            cycle[i] = frame(i);
        }
        try (VideoSink v = new VideoSink(clip, 160, 120, 25)) {
            for (int i = 0; i < FRAMES; i++) {
                v.write(cycle[i % cycle.length]);
            }
        }
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-Xms384m", "-Xmx384m", "-XX:+AlwaysPreTouch", "-cp",
                System.getProperty("java.class.path"), MemoryProbe.class.getName(), clip.toString(), path,
                dir.resolve("out").toString())
                .redirectErrorStream(true).start();
        List<long[]> rss = new ArrayList<>();
        StringBuilder all = new StringBuilder();
        try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            String line;
            while ((line = r.readLine()) != null) {
                all.append(line).append('\n');
                String[] c = line.trim().split(" ");
                if (c.length == 2 && c[0].matches("\\d+") && c[1].matches("\\d+")) {
                    rss.add(new long[] {Long.parseLong(c[0]), Long.parseLong(c[1])});
                }
            }
        }
        assertEquals(0, p.waitFor(), all.toString());
        assertEquals(FRAMES / 500, rss.size(), all.toString());
        long at1000 = rss.get(1)[1];
        long max = rss.stream().filter(x -> x[0] >= 1000).mapToLong(x -> x[1]).max().orElseThrow();
        System.out.println(path + " path: resident memory, kB, every 500 frames: " + all.toString().replace('\n', ' '));
        assertTrue(max <= 1.10 * at1000, "RSS " + at1000 + " kB at frame 1000, up to " + max + " kB later:\n" + all);
        assertTrue(Files.size(clip) > 0);
    }
}
