package org.wormsim.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.ConfigException;
import org.wormsim.base.ConfigLoader;
import org.wormsim.base.InputException;
import org.wormsim.model.WormConfig;

class ConfigLoaderTest {
    private final ConfigLoader<WormConfig> loader = ModelConfigs.loader();

    @TempDir
    Path dir;

    private ConfigException rejects(String json) throws Exception {
        Path f = dir.resolve("c.json");
        Files.writeString(f, json);
        return assertThrows(ConfigException.class, () -> loader.load(f, List.of()));
    }

    @Test
    void overrideFileChangesOnlyTheKeysItNames() throws Exception {
        Path f = dir.resolve("c.json");
        Files.writeString(f, "{\"cpg\": {\"intervalMs\": 120}, \"environment\": {\"friction\": {\"lateral\": 5}}}");
        WormConfig c = loader.load(f, List.of());
        assertEquals(120, c.cpg().intervalMs());
        assertEquals(5, c.environment().friction().lateral());
        assertEquals(0.1, c.environment().friction().axial());
        assertEquals(22, c.cpg().wavelengthJoints());
    }

    @Test
    void setOverridesOneValueIncludingListElements() {
        WormConfig c = loader.load(null, List.of("cpg.intervalMs=120", "cpg.weights[3]=0.5", "numerics.engine=PLANAR"));
        assertEquals(120, c.cpg().intervalMs());
        assertEquals(0.5, c.cpg().weights().get(3));
        assertEquals("PLANAR", c.numerics().engine().name());
    }

    @Test
    void unknownKeyIsRejectedNamingIt() throws Exception {
        ConfigException e = rejects("{\"cpg\": {\"intervalMS\": 120}}");
        assertEquals("cpg.intervalMS", e.field());
    }

    @Test
    void negativeValueIsRejectedNamingTheField() {
        ConfigException e = assertThrows(ConfigException.class,
                () -> loader.load(null, List.of("environment.friction.lateral=-1")));
        assertEquals("environment.friction.lateral", e.field());
        assertTrue(e.getMessage().contains("must be in [0, 100]"), e.getMessage());
    }

    @Test
    void nanIsRejected() {
        ConfigException e = assertThrows(ConfigException.class, () -> loader.load(null, List.of("muscles.fMaxNm=NaN")));
        assertEquals("muscles.fMaxNm", e.field());
    }

    @Test
    void missingValueIsRejected() throws Exception {
        ConfigException e = rejects("{\"muscles\": {\"fMaxNm\": null}}");
        assertEquals("muscles.fMaxNm", e.field());
    }

    @Test
    void wrongLengthWeightsAreRejected() throws Exception {
        ConfigException e = rejects("{\"cpg\": {\"weights\": [1, 1, 1]}}");
        assertEquals("cpg.weights", e.field());
        assertTrue(e.getMessage().contains("24"), e.getMessage());
    }

    @Test
    void wrongTypeIsRejectedNamingTheField() {
        ConfigException e = assertThrows(ConfigException.class,
                () -> loader.load(null, List.of("cpg.intervalMs=fast")));
        assertEquals("cpg.intervalMs", e.field());
    }

    @Test
    void unknownSetKeyIsRejected() {
        ConfigException e = assertThrows(ConfigException.class, () -> loader.load(null, List.of("cpg.speed=3")));
        assertEquals("cpg.speed", e.field());
    }

    @Test
    void malformedOverrideFileIsAnInputErrorNamingTheFile() throws Exception {
        Path f = dir.resolve("bad.json");
        Files.writeString(f, "{ not json");
        InputException e = assertThrows(InputException.class, () -> loader.load(f, List.of()));
        assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
    }
}
