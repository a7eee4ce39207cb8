/** Picocli command-line front end: parses, validates and delegates each subcommand. */
package org.wormsim.cli;
