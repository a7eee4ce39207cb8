/** Controllers that turn time and body state into muscle activations, starting with the clock-driven CPG. */
package org.wormsim.control;
