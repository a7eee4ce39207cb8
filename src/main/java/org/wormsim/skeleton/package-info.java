/** Skeletons of N+1 points and their segmentation from paths, shared by simulator and analyzer. */
package org.wormsim.skeleton;
