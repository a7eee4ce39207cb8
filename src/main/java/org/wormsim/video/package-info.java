/** The only package that touches JavaCV/OpenCV: frame sources and sinks and Mat to image conversion. */
package org.wormsim.video;
