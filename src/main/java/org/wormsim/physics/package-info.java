/** The only package that touches ode4j: builds the worm world, applies joint torques and friction, steps it and takes snapshots. */
package org.wormsim.physics;
