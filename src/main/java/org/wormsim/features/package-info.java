/** Locomotion feature extraction per frame and summary statistics per clip. */
package org.wormsim.features;
