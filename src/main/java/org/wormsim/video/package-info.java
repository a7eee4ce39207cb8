/** Frames in and out through JavaCV (FFmpeg, OpenCV): frame sources (videos, image folders), video sinks, overlays, and the Mat form of an image. */
package org.wormsim.video;
