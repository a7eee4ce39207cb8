package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;
import org.wormsim.base.ConfigException;
import org.wormsim.base.FrameRange;
import org.wormsim.base.Json;
import org.wormsim.base.Roi;

class AnalyzerConfigTest {
    private static ConfigException rejected(String... sets) {
        return assertThrows(ConfigException.class, () -> AnalyzerConfig.loader().load(null, List.of(sets)));
    }

    @Test
    void roiAndFrameRangeAreTypedWhenLoaded() {
        AnalyzerConfig c = AnalyzerConfig.loader().load(null, List.of("input.roi=25,61,691,515", "input.frames=\"10:\""));
        assertEquals(new Box(25, 61, 691, 515), c.input().roi().box());
        assertEquals(new FrameRange(10, FrameRange.END), c.input().frames());
        assertEquals(Roi.WHOLE_FRAME, AnalyzerConfig.loader().defaults().input().roi());
        assertEquals(FrameRange.ALL, AnalyzerConfig.loader().defaults().input().frames());
    }

    @Test
    void settingsWrittenAsJsonLoadBackEqual() throws Exception {
        AnalyzerConfig c = AnalyzerConfig.loader().load(null, List.of("input.roi=\"1,2,30,40\"", "input.frames=\"0:59\"",
                "threshold.method=adaptive", "stage.mode=off", "thinning.algorithm=zhang_suen"));
        String json = Json.mapper().writeValueAsString(c);
        assertEquals(c, AnalyzerConfig.loader().bind(Json.mapper().readTree(json)));
        assertEquals("1,2,30,40", Json.mapper().readTree(json).at("/input/roi").asText());
        assertEquals("0:59", Json.mapper().readTree(json).at("/input/frames").asText());
    }

    @Test
    void enumSettingsReadInAnyCase() {
        AnalyzerConfig c = AnalyzerConfig.loader().load(null, List.of("threshold.polarity=light", "stage.mode=On"));
        assertEquals(Polarity.LIGHT, c.threshold().polarity());
        assertEquals(StageMode.ON, c.stage().mode());
    }

    @Test
    void badValuesAreRejectedNamingTheKey() {
        assertEquals("input.roi: expected x,y,w,h, got '1,2'", rejected("input.roi=1,2").getMessage());
        assertEquals("input.frames: needs 0 <= from <= to, got '9:3'", rejected("input.frames=\"9:3\"").getMessage());
        assertEquals("stage.mode: must be one of off, on, auto (in any case), got 'sometimes'",
                rejected("stage.mode=sometimes").getMessage());
        assertEquals("input.fps", rejected("input.fps=-1").field());
    }

    @Test
    void overridesKeepTheRestOfTheSettings() {
        AnalyzerConfig d = AnalyzerConfig.loader().defaults();
        AnalyzerConfig c = d.withThreshold(d.threshold().withMethod(ThresholdMethod.ADAPTIVE));
        assertEquals(ThresholdMethod.ADAPTIVE, c.threshold().method());
        assertEquals(d.threshold().local(), c.threshold().local());
        assertEquals(d.input(), c.input());
        assertThrows(ConfigException.class, () -> d.threshold().adaptive().withBlockSize(4));
    }
}
