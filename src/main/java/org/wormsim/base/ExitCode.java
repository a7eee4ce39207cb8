package org.wormsim.base;

/** What the process's exit code tells the shell or the batch system that ran a command. */
public enum ExitCode {
    /** Everything asked for was done. */
    OK(0),
    /** A batch finished, but some of its items failed; the summary names them. */
    PARTIAL(1),
    /** A user error ({@link UserException}): one line on stderr names the file, field or frame. */
    USAGE(2),
    /** A bug: the stack trace follows the one-line message. */
    INTERNAL(70);

    private final int code;

    ExitCode(int code) {
        this.code = code;
    }

    /** The process exit code. */
    public int code() {
        return code;
    }
}
