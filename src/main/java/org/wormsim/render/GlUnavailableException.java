package org.wormsim.render;

import org.wormsim.base.UserException;

/**
 * No usable OpenGL for rendering: a user error (exit code 2, no stack trace) whose message is one
 * line naming what to install.
 */
public final class GlUnavailableException extends UserException {
    private static final long serialVersionUID = 1L;

    public GlUnavailableException(String message) {
        super(message);
    }

    public GlUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
