/** Immutable parameters of a worm and its run (body, muscles, environment, controllers, numerics), each record validating itself when it is made. */
package org.wormsim.model;
