/** The physics engine interface and what both engines share: the joint torque law, the state bounds every engine checks and the failure they throw. */
package org.wormsim.physics;
