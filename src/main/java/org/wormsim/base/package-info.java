/**
 * The ground floor every layer shares: pixel rectangles, grey and binary images, the user-error
 * hierarchy with its exit codes, the one strict JSON mapper and settings loader, atomic files and
 * the program version. It depends on no other package of wormsim.
 */
package org.wormsim.base;
