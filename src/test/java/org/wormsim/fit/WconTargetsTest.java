package org.wormsim.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.InputException;
import org.wormsim.wcon.WconTestFiles;

/** A multi-worm WCON target is one target per worm, or those of the ids asked for. */
class WconTargetsTest {
    @TempDir
    Path dir;

    @Test
    void everyWormIsATargetAndIdsPickSome() throws Exception {
        Path f = WconTestFiles.write(dir.resolve("plate.wcon"), WconTestFiles.threeWorms(81));

        List<Target> all = Targets.loadAll(Targets.Spec.of(f, null));
        List<Target> two = Targets.loadAll(Targets.Spec.of(f, "0:60", null, List.of("2")));

        assertEquals(List.of("plate-1", "plate-2", "plate-3"), all.stream().map(Target::name).toList());
        assertEquals(List.of("plate-2"), two.stream().map(Target::name).toList());
        assertEquals(0.3, two.get(0).goals().get(Feature.FREQUENCY).values()[0], 0.03, "worm 2 waves at 0.3 Hz");
        assertTrue(two.get(0).description().startsWith("frames 0:60"), two.get(0).description());
        InputException e = assertThrows(InputException.class, () -> Targets.loadAll(Targets.Spec.of(f, null, null, List.of("9"))));
        assertTrue(e.getMessage().contains("no worm with id 9 (ids in the file: 1, 2, 3)"), e.getMessage());
    }
}
