/** The WormAnalyzer's stages on OpenCV Mats (threshold, regions, holes, thinning, pruning, tips, stage motion) that turn a frame into its centre line. */
package org.wormsim.analyzer;
