package org.wormsim.model;

/**
 * Everything that defines a simulated worm and its run: body, muscles, environment, controller and
 * numerics. Cross-field rules are checked here (one CPG weight per joint).
 */
public record WormConfig(Body body, Muscles muscles, Environment environment, Cpg cpg, Numerics numerics) {
    public WormConfig {
        Check.present("body", body);
        Check.present("muscles", muscles);
        Check.present("environment", environment);
        Check.present("cpg", cpg);
        Check.present("numerics", numerics);
        if (cpg.weights().size() != body.jointCount()) {
            throw new ConfigException("cpg.weights", "needs one weight per joint (" + body.jointCount()
                    + "), got " + cpg.weights().size());
        }
    }

    public WormConfig withNumerics(Numerics n) {
        return new WormConfig(body, muscles, environment, cpg, n);
    }

    public WormConfig withFriction(Friction f) {
        return withEnvironment(environment.withFriction(f));
    }

    public WormConfig withEnvironment(Environment e) {
        return new WormConfig(body, muscles, e, cpg, numerics);
    }
}
