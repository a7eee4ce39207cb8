/** Which end is the head: automatic choice from the body's own cues, manual tags, head tracking through a clip, and the Swing tagging tool kept apart from its model. */
package org.wormsim.headtag;
