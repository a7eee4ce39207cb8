/**
 * The jMonkeyEngine scene of the worm in its headless, offscreen and windowed modes (the viewer and its app states,
 * the offscreen {@link org.wormsim.microscope.TopDownRenderer}, the choice of GL backend); the only package that
 * touches jMonkeyEngine.
 */
package org.wormsim.render;
