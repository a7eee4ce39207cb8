/** The ode4j 3D engine: builds the worm world, drives its joints, puts it on the agar, steps it and takes snapshots; the only package that references ode4j. */
package org.wormsim.physics.ode;
