package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.wormsim.base.GrayImage;
import org.wormsim.io.ModelConfigs;
import org.wormsim.microscope.TopDownView;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

class OffscreenRendererTest {
    private final Body body = ModelConfigs.defaults().body();

    @Test
    void wormAtRestIsOneDarkElongatedRegionOfItsLengthInPixels() throws Exception {
        GlAssumptions.assumeOffscreenGl();
        double umPerPx = 2.5;
        BodyState rest = WavePhysics.atRest(body).snapshot();
        GrayImage f;
        try (OffscreenRenderer r = OffscreenRenderer.open(body, 640, 480, 1)) {
            f = r.render(rest, new TopDownView(640, 480, umPerPx, 0, 0));
        }
        Path out = Path.of("target", "render-test");
        Files.createDirectories(out);
        ImageIO.write(f.toBufferedImage(), "png", out.resolve("worm-at-rest.png").toFile());
        Regions.Region worm = Regions.largestDark(f, 128);
        assertEquals(1, Regions.countDark(f, 128, 20), "dark regions of ≥ 20 px");
        double expectedLen = body.lengthUm() / umPerPx;
        assertEquals(expectedLen, worm.lengthPx(), 3, "worm length, px");
        assertEquals(80 / umPerPx, worm.widthPx(), 3, "worm width, px");
        assertTrue(worm.lengthPx() > 5 * worm.widthPx(), "elongated");
        assertTrue(Regions.meanOutside(f, 128) > 180, "light background");
    }
}
