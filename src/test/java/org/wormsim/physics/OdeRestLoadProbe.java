package org.wormsim.physics;

import java.util.Locale;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;
import org.wormsim.model.MuscleActivations;
import org.wormsim.model.WormConfig;

/**
 * Measurement probe (not a unit test): the straight relaxed worm on compliant contacts
 * ({@link OdeOptions#withCompliantContacts}) after 1 s at rest, and each segment's load read from its
 * sink: load = 4 k (r − z) (four corner springs k, at rest the dampers carry nothing), as a multiple
 * of its weight m g. 1.0 everywhere = a determinate, flat support (the planar engine's N = m g/4 per
 * corner). docs/PHYSICS.md "Fidelity: planar vs 3D".
 *
 * <pre>
 *   nice java -cp target/classes:target/test-classes:$(cat cp.txt) org.wormsim.physics.OdeRestLoadProbe K_N_PER_M C_NS_PER_M
 * </pre>
 */
public final class OdeRestLoadProbe {
    private OdeRestLoadProbe() {
    }

    public static void main(String[] a) {
        double k = Double.parseDouble(a[0]);
        double c = Double.parseDouble(a[1]);
        WormConfig config = OdeReference.config();
        Body body = config.body();
        double g = config.environment().gravityMPerS2();
        try (OdeWorm w = new OdeWorm(config, OdeOptions.defaults().withCompliantContacts(k, c))) {
            MuscleActivations relaxed = MuscleActivations.relaxed(body.jointCount());
            while (w.timeS() < 1.0 - 1e-9) {
                w.step(relaxed);
            }
            BodyState s = w.snapshot();
            StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "k=%g N/m c=%g N s/m, load/weight:", k, c));
            double total = 0;
            for (int i = 0; i < body.segmentCount(); i++) {
                double sinkM = (body.segment(i).radiusUm() - s.pose(i, 2)) * 1e-6;
                double ratio = 4 * k * sinkM / (body.segmentMassKg(i) * g);
                total += 4 * k * sinkM;
                b.append(String.format(Locale.ROOT, " %.3f", ratio));
            }
            b.append(String.format(Locale.ROOT, "%n  sum of loads / W g = %.4f", total / (body.massKg() * g)));
            System.out.println(b);
        }
    }
}
