/**
 * The clip pipeline's use cases: a clip analysed into centre lines and outputs (its decode, prepare
 * and analysis threads, stage tracking, provenance), head tagging, and skeletonizing.
 */
package org.wormsim.clip;
