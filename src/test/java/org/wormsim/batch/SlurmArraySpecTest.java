package org.wormsim.batch;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;

class SlurmArraySpecTest {
    @Test
    void consecutiveIndicesBecomeRangesAndReadBackAsThemselves() {
        List<Integer> idx = List.of(7, 0, 1, 2, 3, 5, 8);
        String spec = Slurm.arraySpec(idx);
        assertEquals("0-3,5,7-8", spec);
        assertEquals(idx.stream().sorted().toList(), Slurm.parseArraySpec(spec));
    }
}
