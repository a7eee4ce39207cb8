/** Video and image input and output through JavaCV (FFmpeg, OpenCV): frame sources, video sinks, overlays and stage motion. */
package org.wormsim.video;
