package org.wormsim.cli;

import org.wormsim.base.InputException;
import org.wormsim.batch.BatchFolder;
import picocli.CommandLine.Option;

/** How a command that can be resumed treats an output folder that already holds its work. */
final class ResumeOptions {
    @Option(names = "--resume", description = "Continue the work in --out: run only what is missing or failed.")
    private boolean resume;

    @Option(names = "--force", description = "Start again, replacing what --out holds.")
    private boolean force;

    /** FRESH (the folder must not hold other work), RESUME or FORCE; both options together are refused. */
    BatchFolder.Start start() {
        if (resume && force) {
            throw new InputException("--resume and --force: choose one");
        }
        return force ? BatchFolder.Start.FORCE : resume ? BatchFolder.Start.RESUME : BatchFolder.Start.FRESH;
    }

    boolean resume() {
        return start() == BatchFolder.Start.RESUME;
    }

    boolean force() {
        return start() == BatchFolder.Start.FORCE;
    }
}
