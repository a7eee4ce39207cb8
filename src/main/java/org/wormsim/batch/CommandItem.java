package org.wormsim.batch;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import org.wormsim.base.AtomicFile;
import org.wormsim.base.InputException;

/**
 * A plan item run as a batch item: its command line runs in this process; its log goes to
 * {@code batch/logs/ID.log}, its ending to the {@link Ledger}; an output folder is written under a
 * hidden staging name and renamed into place only when the command succeeded (an old one renamed
 * aside first), so the output folder is complete or absent and a killed task leaves nothing that
 * looks complete; the item is done only once its status says so, after the rename. Local runs and
 * SLURM tasks run items through this one class.
 */
public final class CommandItem implements BatchItem {
    private final Path dir;
    private final BatchPlan.PlanItem item;
    private final CommandRunner runner;
    private final Ledger ledger;
    private final String note;

    /** {@code note} is written in the start mark (e.g. the SLURM task and host). */
    public CommandItem(Path dir, BatchPlan.PlanItem item, CommandRunner runner, String note) {
        this.dir = dir;
        this.item = item;
        this.runner = runner;
        this.ledger = new Ledger(dir);
        this.note = note;
    }

    /** The hidden folder an item's command writes its output folder into ({@code .NAME.part} beside it). */
    public static Path staging(Path dir, String output) {
        Path target = dir.resolve(output);
        return target.resolveSibling("." + target.getFileName() + ".part");
    }

    @Override
    public String id() {
        return item.id();
    }

    @Override
    public boolean upToDate() {
        return ledger.done(item.id()) && (item.output().isEmpty() || Files.isDirectory(dir.resolve(item.output())));
    }

    @Override
    public String run() throws IOException {
        long t0 = System.nanoTime();
        ledger.markStarted(item.id(), note);
        if (!item.output().isEmpty()) {
            AtomicFile.deleteTree(staging(dir, item.output()));
            AtomicFile.deleteTree(aside(dir.resolve(item.output())));
        }
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code;
        try {
            code = runner.run(item.args(), new PrintWriter(out, true), new PrintWriter(err, true));
        } catch (RuntimeException e) {
            ledger.record(new Ledger.Status(item.id(), Ledger.State.FAILED, -1, "internal error: " + e, seconds(t0)));
            throw e;
        }
        AtomicFile.writeString(ledger.logFile(item.id()), "$ wormsim " + String.join(" ", item.args()) + "\n"
                + out + err + "exit code " + code + "\n");
        if (code == 0 && !item.output().isEmpty()) {
            swapIn(staging(dir, item.output()), dir.resolve(item.output()));
        }
        String message = code == 0 ? "" : failureLine(err.toString(), code);
        ledger.record(new Ledger.Status(item.id(), code == 0 ? Ledger.State.DONE : Ledger.State.FAILED, code, message,
                seconds(t0)));
        if (code != 0) {
            throw new InputException(item.id() + ": " + message);
        }
        String text = out.toString().strip();
        return text.isEmpty() ? item.id() + ": done" + (item.output().isEmpty() ? "" : " -> " + dir.resolve(item.output()))
                : text;
    }

    /**
     * Renames {@code staging} to {@code target}; an old target is first renamed aside and deleted
     * after, so {@code target} is at every moment absent or a complete folder, never half deleted.
     */
    private static void swapIn(Path staging, Path target) throws IOException {
        Path old = aside(target);
        if (Files.exists(target)) {
            Files.move(target, old, StandardCopyOption.ATOMIC_MOVE);
        }
        Files.move(staging, target, StandardCopyOption.ATOMIC_MOVE);
        AtomicFile.deleteTree(old);
    }

    /** Where an item's old output folder waits while the new one is renamed in ({@code .NAME.old}). */
    private static Path aside(Path target) {
        return target.resolveSibling("." + target.getFileName() + ".old");
    }

    private static double seconds(long t0) {
        return Math.round((System.nanoTime() - t0) / 1e7) / 100.0;
    }

    /** The command's last {@code wormsim:} error line, without the prefix, or its exit code. */
    private static String failureLine(String err, int code) {
        List<String> lines = err.lines().filter(l -> l.startsWith("wormsim: ")).toList();
        return lines.isEmpty() ? "exit code " + code : lines.get(lines.size() - 1).substring("wormsim: ".length());
    }

}
