package org.wormsim.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.fit.Targets;
import picocli.CommandLine.Option;

/** One {@code --target FILE [--frames from:to] [--motion all|forward|path|turn] [--id ID,...]} of {@code fit}. */
final class FitTargetOptions {
    @Option(names = "--target", required = true, paramLabel = "T",
            description = "Skeleton file, WCON, features summary (*.summary.csv) or literature JSON.")
    private Path file;

    @Option(names = "--frames", paramLabel = "FROM:TO", description = "Frames of the preceding skeleton/WCON target (inclusive).")
    private String frames;

    @Option(names = "--motion", paramLabel = "all|forward|path|turn", description = "forward: measure the preceding skeleton/WCON"
            + " target over its forward stretches only; path: replay its postures and score the path error; turn: score"
            + " its first turn event against the model's own turn (docs/FIT.md).")
    private String motion;

    @Option(names = "--id", split = ",", paramLabel = "ID",
            description = "Worm ids of the preceding WCON target (default: every worm, each its own target).")
    private List<String> ids = new ArrayList<>();

    Targets.Spec spec() {
        return Targets.Spec.of(file, frames, motion, ids);
    }

    /** The target's file name without its extension. */
    String name() {
        return file.getFileName().toString().replaceFirst("\\.[^.]*$", "");
    }

    /** These options as command-line tokens again, for one target's own fit. */
    List<String> args() {
        List<String> args = new ArrayList<>(List.of("--target", file.toString()));
        if (frames != null) {
            args.addAll(List.of("--frames", frames));
        }
        if (motion != null) {
            args.addAll(List.of("--motion", motion));
        }
        if (!ids.isEmpty()) {
            args.addAll(List.of("--id", String.join(",", ids)));
        }
        return args;
    }
}
