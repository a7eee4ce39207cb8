/** Speed measurements behind the README's figures: the simulator, the analyzer and fit evaluations. */
package org.wormsim.bench;
