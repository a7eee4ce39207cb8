/** Controllers that turn time and body state into muscle activations: the CPG and the proprioceptive controller. */
package org.wormsim.control;
