package org.wormsim.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.wormsim.batch.BatchFolder;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code wormsim task DIR INDEX}: one SLURM array task, running item INDEX of the batch in DIR (hidden). */
@Command(name = "task", hidden = true, description = "Run one item of a batch folder (what a SLURM array task runs).")
public final class TaskCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "DIR")
    private Path dir;

    @Parameters(index = "1", paramLabel = "INDEX")
    private int index;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        return BatchFolder.runTask(dir, index, WormsimCommand::runInProcess, spec.commandLine().getOut(),
                spec.commandLine().getErr());
    }
}
