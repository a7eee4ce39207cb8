/** Batches of independent items (clips, sweep runs, fits): what to run, skip, resume, progress, summary, SLURM arrays. */
package org.wormsim.batch;
