/** The fixed-step simulation loop, its recorders and the run output folder. */
package org.wormsim.sim;
