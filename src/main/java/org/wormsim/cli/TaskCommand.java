package org.wormsim.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.wormsim.batch.BatchFolder;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** {@code wormsim task DIR --shards FILE INDEX}: one SLURM array task, the items of shard INDEX of the batch in DIR (hidden). */
@Command(name = "task", hidden = true, description = "Run one item of a batch folder (what a SLURM array task runs).")
public final class TaskCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "DIR")
    private Path dir;

    @Parameters(index = "1", paramLabel = "INDEX")
    private int index;

    @picocli.CommandLine.Option(names = "--shards", required = true, paramLabel = "FILE")
    private Path shards;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        return BatchFolder.runTask(dir, shards, index, WormsimCommand::runInProcess, spec.commandLine().getOut(),
                spec.commandLine().getErr());
    }
}
