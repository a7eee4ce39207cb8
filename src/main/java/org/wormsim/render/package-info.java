/** The only package that touches jMonkeyEngine: the scene in headless, offscreen and windowed modes and microscope rendering. */
package org.wormsim.render;
