package org.wormsim.render;

/** No usable OpenGL for rendering; the message is one line naming what to install. */
public final class GlUnavailableException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public GlUnavailableException(String message) {
        super(message);
    }

    public GlUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
