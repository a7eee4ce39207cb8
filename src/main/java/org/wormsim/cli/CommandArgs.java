package org.wormsim.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import picocli.CommandLine;

/**
 * The options a user gave, as command-line tokens again, from picocli's parse result: what one
 * item of a batch repeats (each clip's {@code analyze}, each target's {@code fit}) so that a new
 * option of the command needs no change here.
 */
final class CommandArgs {
    private CommandArgs() {
    }

    /** The matched options of {@code spec}'s command but those named in {@code drop}, each with its values. */
    static List<String> given(CommandLine.Model.CommandSpec spec, Set<String> drop) {
        List<String> out = new ArrayList<>();
        for (CommandLine.Model.OptionSpec o : spec.commandLine().getParseResult().matchedOptions()) {
            if (drop.contains(o.longestName()) || o.group() != null) {
                continue;
            }
            if (o.arity().max() == 0) {
                out.add(o.longestName());
            } else {
                for (String v : o.originalStringValues()) {
                    out.add(o.longestName());
                    out.add(v);
                }
            }
        }
        return out;
    }

    /** The options of the SLURM mixin and the batch-level ones, which an item never repeats. */
    static final Set<String> BATCH = Set.of("--slurm", "--partition", "--time-limit", "--cpus-per-task", "--mem-per-task",
            "--sbatch-arg", "--items-per-task", "--wait", "--out", "--resume", "--force");
}
