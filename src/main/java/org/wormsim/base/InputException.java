package org.wormsim.base;

/** A user input (file, option, value, frame) that cannot be used; the message is one line naming it. */
public final class InputException extends UserException {
    private static final long serialVersionUID = 1L;

    public InputException(String message) {
        super(message);
    }

    public InputException(String message, Throwable cause) {
        super(message, cause);
    }
}
