/** Centre lines and skeletons, shared by simulator and analyzer: a clip's centre-line frames, skeletons of N+1 points and their segmentation from paths. */
package org.wormsim.skeleton;
