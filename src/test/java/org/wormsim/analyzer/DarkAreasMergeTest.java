package org.wormsim.analyzer;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.wormsim.base.Box;

/** The merge of a plate's dark areas, against the merge taken one pair at a time from the start. */
class DarkAreasMergeTest {
    /** The first pair in order that meets, merged into the first of them; again from the start, until none meets. */
    private static List<Box> pairByPair(List<Box> in) {
        List<Box> out = new ArrayList<>(in);
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int i = 0; i < out.size() && !changed; i++) {
                for (int j = i + 1; j < out.size() && !changed; j++) {
                    Box a = out.get(i);
                    Box b = out.get(j);
                    if (a.meets(b, 1)) {
                        int x = Math.min(a.x(), b.x());
                        int y = Math.min(a.y(), b.y());
                        out.set(i, new Box(x, y, Math.max(a.right(), b.right()) - x, Math.max(a.bottom(), b.bottom()) - y));
                        out.remove(j);
                        changed = true;
                    }
                }
            }
        }
        return out;
    }

    @Test
    void boxesThatMeetEndInTheSameUnionsInTheSameOrderAsMergedOnePairAtATime() {
        Random rnd = new Random(3);
        for (int trial = 0; trial < 300; trial++) {
            List<Box> in = new ArrayList<>();
            int count = 1 + rnd.nextInt(60);
            int field = 40 + rnd.nextInt(400);
            for (int k = 0; k < count; k++) {
                in.add(new Box(rnd.nextInt(field), rnd.nextInt(field), 1 + rnd.nextInt(20), 1 + rnd.nextInt(20)));
            }
            assertEquals(pairByPair(in), DarkAreas.merged(in), "trial " + trial);
        }
    }

    @Test
    void aChainOfBoxesEachTouchingTheNextBecomesOneBoxAndASeparateOneStays() {
        List<Box> in = List.of(new Box(0, 0, 5, 5), new Box(50, 50, 3, 3), new Box(5, 0, 5, 5), new Box(10, 4, 5, 5));
        assertEquals(List.of(new Box(0, 0, 15, 9), new Box(50, 50, 3, 3)), DarkAreas.merged(in));
    }
}
