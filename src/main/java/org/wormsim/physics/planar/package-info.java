/** The pure-Java planar engine: the worm restricted to the agar plane, each step an exact convex minimisation in reduced coordinates. */
package org.wormsim.physics.planar;
