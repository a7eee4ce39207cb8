package org.wormsim.batch;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * The state of every item of a batch folder, from its files (the {@link Ledger}) and, for a
 * batch on SLURM, {@code squeue}: done, failed, corrupt (its status file cannot be read), pending,
 * running, killed (started, ended without a status and no longer queued) or missing (never started,
 * or done but its output folder is gone).
 */
public final class JobsReport {
    /** An item's state. */
    public enum State {
        DONE, FAILED, CORRUPT, PENDING, RUNNING, KILLED, MISSING;

        String token() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /** One item's line. */
    public record Line(int index, String id, State state, String detail) {
    }

    private final List<Line> lines;

    private JobsReport(List<Line> lines) {
        this.lines = List.copyOf(lines);
    }

    public static JobsReport of(Path dir) throws IOException {
        BatchPlan plan = BatchPlan.read(dir);
        Map<Integer, String> queue = SlurmOptions.of(dir).isEmpty() ? Map.of() : Slurm.queued(dir);
        Ledger ledger = new Ledger(dir);
        List<Line> lines = new ArrayList<>();
        for (int i = 0; i < plan.items().size(); i++) {
            String id = plan.items().get(i).id();
            Optional<Ledger.Status> s = ledger.status(id);
            String q = queue.get(i);
            String output = plan.items().get(i).output();
            if (s.isPresent() && s.get().state() == Ledger.State.DONE && !output.isEmpty()
                    && !Files.isDirectory(dir.resolve(output))) {
                lines.add(new Line(i, id, State.MISSING, "done, but " + dir.resolve(output) + " is gone; --resume redoes it"));
            } else if (s.isPresent()) {
                Ledger.Status x = s.get();
                lines.add(new Line(i, id, switch (x.state()) {
                    case DONE -> State.DONE;
                    case FAILED -> State.FAILED;
                    case CORRUPT -> State.CORRUPT;
                }, x.state() == Ledger.State.DONE ? x.seconds() + " s" : x.message()));
            } else if (q != null) {
                boolean started = ledger.started(id);
                lines.add(started ? new Line(i, id, State.RUNNING, ledger.startNote(id))
                        : new Line(i, id, State.PENDING, q.equals("PENDING") ? "queued" : "next in a running task"));
            } else if (ledger.started(id)) {
                lines.add(new Line(i, id, State.KILLED, "started (" + ledger.startNote(id)
                        + ") and ended without a status: cancelled or killed; --resume redoes it"));
            } else {
                lines.add(new Line(i, id, State.MISSING, "not run"));
            }
        }
        return new JobsReport(lines);
    }

    public List<Line> lines() {
        return lines;
    }

    public Map<State, Integer> counts() {
        Map<State, Integer> c = new EnumMap<>(State.class);
        for (Line l : lines) {
            c.merge(l.state(), 1, Integer::sum);
        }
        return c;
    }

    /** True when no item is pending or running. */
    public boolean finished() {
        return lines.stream().noneMatch(l -> l.state() == State.PENDING || l.state() == State.RUNNING);
    }

    public boolean allDone() {
        return lines.stream().allMatch(l -> l.state() == State.DONE);
    }

    public void print(PrintWriter out) {
        int w = lines.stream().mapToInt(l -> l.id().length()).max().orElse(4);
        for (Line l : lines) {
            out.println(String.format(Locale.ROOT, "%-" + w + "s  %-7s  %s", l.id(), l.state().token(), l.detail()));
        }
        StringBuilder b = new StringBuilder().append(lines.size()).append(" items:");
        String sep = " ";
        for (Map.Entry<State, Integer> e : counts().entrySet()) {
            b.append(sep).append(e.getValue()).append(' ').append(e.getKey().token());
            sep = ", ";
        }
        out.println(b);
        out.flush();
    }
}
