/**
 * WCON, the tracker-commons format of worm tracks: our skeletons written as WCON, and WCON from
 * any tracker read (units, chunks and zipped files, several worms per file, gaps) into skeleton series.
 */
package org.wormsim.wcon;
