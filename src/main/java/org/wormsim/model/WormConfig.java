package org.wormsim.model;

import org.wormsim.base.ConfigException;

/**
 * Everything that defines a simulated worm and its run: body, muscles, environment, CPG, controller
 * choice and numerics. Cross-field rules are checked here (one CPG weight per joint; the
 * proprioceptive controller's fields fit in the body).
 */
public record WormConfig(Body body, Muscles muscles, Environment environment, Cpg cpg, ControllerChoice controller,
        Numerics numerics) {
    public WormConfig {
        Check.present("body", body);
        Check.present("muscles", muscles);
        Check.present("environment", environment);
        Check.present("cpg", cpg);
        Check.present("controller", controller);
        Check.present("numerics", numerics);
        if (cpg.weights().size() != body.jointCount()) {
            throw new ConfigException("cpg.weights", "needs one weight per joint (" + body.jointCount()
                    + "), got " + cpg.weights().size());
        }
        Proprioception p = controller.proprioceptive();
        if (p.headJoints() >= body.jointCount()) {
            throw new ConfigException("controller.proprioceptive.headJoints",
                    "must be fewer than the joints (" + body.jointCount() + "), got " + p.headJoints());
        }
        if (p.headSensedJoints() > body.jointCount()) {
            throw new ConfigException("controller.proprioceptive.headSensedJoints",
                    "must be at most the joints (" + body.jointCount() + "), got " + p.headSensedJoints());
        }
        if (p.receptiveJoints() >= body.jointCount()) {
            throw new ConfigException("controller.proprioceptive.receptiveJoints",
                    "must be fewer than the joints (" + body.jointCount() + "), got " + p.receptiveJoints());
        }
    }

    public WormConfig withNumerics(Numerics n) {
        return new WormConfig(body, muscles, environment, cpg, controller, n);
    }

    public WormConfig withFriction(Friction f) {
        return withEnvironment(environment.withFriction(f));
    }

    public WormConfig withEnvironment(Environment e) {
        return new WormConfig(body, muscles, e, cpg, controller, numerics);
    }

    public WormConfig withCpg(Cpg c) {
        return new WormConfig(body, muscles, environment, c, controller, numerics);
    }

    public WormConfig withController(ControllerChoice c) {
        return new WormConfig(body, muscles, environment, cpg, c, numerics);
    }
}
