/**
 * Multi-worm tracking: links each frame's worm detections into tracks with identities, following
 * touching worms as one blob and re-linking them when they part, or giving the identities up when
 * the parting is ambiguous.
 */
package org.wormsim.track;
