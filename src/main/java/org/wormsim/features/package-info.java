/** Locomotion features, the one implementation: per frame, motion states and events, summary statistics per clip, and how a clip is measured. */
package org.wormsim.features;
