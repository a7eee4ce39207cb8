package org.wormsim.base;

/**
 * An error the user can mend: a bad file, option, value or frame. The message is one line naming
 * it (line breaks and other control characters in it, e.g. from a file's text, become {@code ?});
 * the command line prints it without a stack trace and exits with {@link #exitCode()}.
 */
public abstract class UserException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    protected UserException(String message) {
        super(oneLine(message));
    }

    protected UserException(String message, Throwable cause) {
        super(oneLine(message), cause);
    }

    private static String oneLine(String message) {
        if (message == null) {
            return null;
        }
        StringBuilder b = new StringBuilder(message.length());
        for (int i = 0; i < message.length(); i++) {
            char c = message.charAt(i);
            b.append(Character.isISOControl(c) || c == '\u2028' || c == '\u2029' ? '?' : c);
        }
        return b.toString();
    }

    /** The exit code of a command that stops on this error. */
    public ExitCode exitCode() {
        return ExitCode.USAGE;
    }
}
