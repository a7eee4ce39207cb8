/** Replays of measured postures through the physics: the input files, the run and its path against the real one. */
package org.wormsim.replay;
