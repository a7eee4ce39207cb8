/** Immutable body geometry, muscle, friction, controller and simulation parameters, loaded from JSON and validated. */
package org.wormsim.model;
