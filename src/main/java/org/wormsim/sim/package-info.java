/** The fixed-step simulation loop, the choice of engine, its recorders, headless runs and the run output folder. */
package org.wormsim.sim;
