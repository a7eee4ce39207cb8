/** WormAnalyzer pipeline stages (threshold, regions, holes, thinning, pruning) that turn frames into body-file paths. */
package org.wormsim.analyzer;
