package org.wormsim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.wormsim.base.ConfigException;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.Behaviour;
import org.wormsim.model.Cpg;
import org.wormsim.model.Direction;

/** Reversals and turns drawn at their rates ({@code cpg.behaviour}): reproducible, at the rates asked, in the escape order. */
class BehaviourDrawTest {
    @Test
    void theSameSeedDrawsTheSameEventsHoweverFarTheDrawHasGone() {
        Behaviour b = new Behaviour(3, 1, 2, 0.5, 42);
        BehaviourDraw once = new BehaviourDraw(b, 2);
        once.extendTo(600);
        BehaviourDraw steps = new BehaviourDraw(b, 2);
        for (double t = 0; t <= 600; t += 0.01) {
            steps.extendTo(t);
        }
        steps.extendTo(600);
        assertEquals(once.reversals(), steps.reversals());
        assertEquals(once.turns(), steps.turns());
        assertTrue(once.reversals().size() > 10, "events drawn: " + once.reversals().size());
        BehaviourDraw other = new BehaviourDraw(new Behaviour(3, 1, 2, 0.5, 43), 2);
        other.extendTo(600);
        assertTrue(!other.reversals().equals(once.reversals()), "another seed, other draws");
    }

    /**
     * A cycle is an exponential forward stretch of mean 60/2 = 30 s and an exponential reversal of
     * mean 3 s, so over T = 36000 s there are about T/33 = 1091 reversals, with a standard deviation
     * of √(T·σ²/μ³) = √(36000 · (30² + 3²) / 33³) ≈ 30 (renewal theory); allowed: 4 of them.
     */
    @Test
    void reversalsComeAtTheirRate() {
        BehaviourDraw d = new BehaviourDraw(new Behaviour(2, 0, 3, 0, 7), 2);
        d.extendTo(36_000);
        int reversals = d.reversals().size() / 2;
        System.out.println("2 reversals a minute, 3 s each, over 10 h: " + reversals + " drawn (expected about 1091)");
        assertEquals(1091, reversals, 120);
        assertEquals(List.of(), d.turns());
    }

    @Test
    void everyReversalEndsInATurnWhenToldAndTheWormThenCrawlsForward() {
        Cpg base = ModelConfigs.defaults().cpg();
        BehaviourDraw d = new BehaviourDraw(new Behaviour(2, 0, 3, 1, 5), base.turn().durationS());
        d.extendTo(1200);
        assertEquals(d.reversals().size(), d.turns().size());
        Cpg c = base.withSchedules(d.reversals(), d.turns());
        for (int i = 0; i < d.turns().size(); i++) {
            double rev = d.reversals().get(i);
            double turn = d.turns().get(i);
            assertTrue(turn > rev, "the turn ends the reversal");
            assertEquals(Direction.BACKWARD, c.directionAt((rev + turn) / 2));
            assertEquals(Direction.FORWARD, c.directionAt(turn + 0.5 * base.turn().durationS()));
        }
    }

    @Test
    void drawingAndSchedulingAtOnceIsRefused() {
        ConfigException e = assertThrows(ConfigException.class, () -> ModelConfigs.loader().load(null, null,
                List.of("cpg.reversals=[5]", "cpg.behaviour.reversalsPerMin=1")));
        assertEquals("cpg.behaviour", e.field());
    }

    @Test
    void aControllerWithRatesIsTheSameEveryRun() {
        Cpg c = ModelConfigs.loader().load(null, null, List.of("cpg.behaviour.reversalsPerMin=6",
                "cpg.behaviour.turnAfterReversal=0.5")).cpg();
        CpgController a = new CpgController(c);
        CpgController b = new CpgController(c);
        for (double t = 0; t < 120; t += 0.01) {
            assertEquals(a.update(t, null), b.update(t, null), "t = " + t);
        }
    }
}
