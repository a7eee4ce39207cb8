/** Comparison reports of simulation against video, with plots. */
package org.wormsim.report;
