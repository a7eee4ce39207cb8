/** Head tagging and head tracking, with the Swing tagging tool kept separate from its model. */
package org.wormsim.headtag;
