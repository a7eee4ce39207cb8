/** WormAnalyzer pipeline stages on OpenCV Mats (threshold, regions, holes, thinning, pruning, tips) that turn frames into body-file paths. */
package org.wormsim.analyzer;
