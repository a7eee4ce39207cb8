/** File formats (config, body, skeleton, WCON, CSV), atomic writes and the one strict Jackson mapper. */
package org.wormsim.io;
