/**
 * The synthetic microscope: what a top-down camera sees (view, camera motion, plate drift), its optics (blur, noise,
 * illumination, body core and halo) and the clip loop that writes frames, drawn by a {@link
 * org.wormsim.microscope.TopDownRenderer} it is given, with their ground-truth skeleton and WCON.
 */
package org.wormsim.microscope;
