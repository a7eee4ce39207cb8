/** What people look at: feature tables of clips, comparison reports of simulation against video, fit reports, and their plots. */
package org.wormsim.report;
