/** The project's file formats: centre-line and skeleton files, feature tables, model configs and presets, inputs named on a command line. */
package org.wormsim.io;
