package org.wormsim.base;

/**
 * An error the user can mend: a bad file, option, value or frame. The message is one line naming
 * it; the command line prints it without a stack trace and exits with {@link #exitCode()}.
 */
public abstract class UserException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    protected UserException(String message) {
        super(message);
    }

    protected UserException(String message, Throwable cause) {
        super(message, cause);
    }

    /** The exit code of a command that stops on this error. */
    public ExitCode exitCode() {
        return ExitCode.USAGE;
    }
}
