package org.wormsim.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.wormsim.base.InputException;
import org.wormsim.base.IoProblem;
import org.wormsim.base.Json;
import org.wormsim.skeleton.SkeletonSeries;
import org.wormsim.wcon.Wcon;
import org.wormsim.wcon.WconReader;

/**
 * Finds skeleton inputs given on a command line: skeleton files ({@code *.skeleton.csv} or
 * {@code skeleton.csv}), WCON files ({@code *.wcon}, {@code *.wcon.zip}) and folders holding them (such as a
 * {@code simulate} output folder; not searched recursively). Where a folder holds a skeleton file
 * and a WCON file of the same name, only the skeleton file is taken (they hold the same frames).
 * Each input gets a clip name: its file name without the suffix, prefixed by its folder's name
 * when that name is already taken (e.g. two {@code simulate} folders both holding {@code worm}).
 */
public final class SkeletonInputs {
    /** One input and the name it is reported under. */
    public record Input(String name, Path file) {
    }

    /** The record a {@code simulate} folder holds ({@code sim.RunOutput}): program, options, completeness. */
    public static final String RUN_RECORD = "run.json";

    private SkeletonInputs() {
    }

    public static List<Input> resolve(List<Path> args) {
        List<Path> files = new ArrayList<>();
        for (Path a : args) {
            if (Files.isDirectory(a)) {
                requireFinished(a);
                List<Path> found = inFolder(a);
                if (found.isEmpty()) {
                    throw new InputException(a + ": folder holds no *.skeleton.csv, skeleton.csv, *.wcon or *.wcon.zip file");
                }
                files.addAll(found);
            } else if (Files.isRegularFile(a)) {
                if (stem(a) == null) {
                    throw new InputException(a + ": not a skeleton file (*.skeleton.csv, skeleton.csv) or WCON (*.wcon,"
                            + " *.wcon.zip)");
                }
                files.add(a);
            } else {
                IoProblem.requireFileOrFolder(a);
                throw new InputException(a + ": no such file or folder");
            }
        }
        List<Input> out = new ArrayList<>();
        Set<String> taken = new HashSet<>();
        for (Path f : files) {
            String name = stem(f);
            if (taken.contains(name)) {
                Path parent = f.toAbsolutePath().getParent();
                name = (parent.getFileName() == null ? "root" : parent.getFileName().toString()) + "-" + name;
            }
            String base = name;
            for (int k = 2; taken.contains(name); k++) {
                name = base + "-" + k;
            }
            taken.add(name);
            out.add(new Input(name, f));
        }
        return out;
    }

    /**
     * Refuses a folder that an unfinished writer holds (a hidden {@code .NAME.partial-PID} folder) and a
     * {@code simulate} folder whose {@code run.json} says the run did not complete (it diverged or did
     * not move): its frames are not a run of the asked duration. Naming the skeleton file measures them anyway.
     */
    static void requireFinished(Path dir) {
        Path name = dir.toAbsolutePath().normalize().getFileName();
        if (name != null && name.toString().matches("\\..+\\.(partial|old)-\\d+")) {
            throw new InputException(dir + ": the unfinished output of a writer, not a result");
        }
        Path run = dir.resolve(RUN_RECORD);
        if (!Files.isRegularFile(run)) {
            return;
        }
        JsonNode n;
        try {
            n = Json.mapper().readTree(run.toFile());
        } catch (IOException e) {
            throw new InputException(run + ": not a readable run record (" + IoProblem.reason(e) + ")");
        }
        if (n != null && n.path("complete").isBoolean() && !n.path("complete").asBoolean()) {
            throw new InputException(dir + ": the run did not complete (" + n.path("failure").asText("no reason recorded")
                    + "); name its skeleton file to measure its " + n.path("framesRecorded").asInt() + " frames anyway");
        }
    }

    /** Reads a skeleton file or a WCON file of one worm, by its name. */
    public static SkeletonSeries load(Path file) {
        return isWcon(file) ? WconReader.read(file) : SkeletonFile.read(file);
    }

    /** Whether {@code file} is named as WCON ({@code *.wcon} or {@code *.wcon.zip}). */
    public static boolean isWcon(Path file) {
        String n = file.getFileName().toString();
        return n.endsWith(".wcon") || n.endsWith(Wcon.ZIP_SUFFIX);
    }

    private static List<Path> inFolder(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            List<Path> all = s.filter(Files::isRegularFile).filter(p -> stem(p) != null).sorted().toList();
            Set<String> csvStems = new HashSet<>();
            for (Path p : all) {
                if (!isWcon(p)) {
                    csvStems.add(stem(p));
                }
            }
            return all.stream().filter(p -> !isWcon(p) || !csvStems.contains(stem(p))).toList();
        } catch (IOException e) {
            throw new InputException(dir + ": cannot list folder: " + e.getMessage());
        }
    }

    /** The clip name of a skeleton input, or null when the file is not one. */
    static String stem(Path p) {
        String n = p.getFileName().toString();
        if (n.equals("skeleton.csv")) {
            return "skeleton";
        }
        if (n.endsWith(SkeletonFile.SUFFIX) && n.length() > SkeletonFile.SUFFIX.length()) {
            return n.substring(0, n.length() - SkeletonFile.SUFFIX.length());
        }
        for (String suffix : new String[] {".wcon", Wcon.ZIP_SUFFIX}) {
            if (n.endsWith(suffix) && n.length() > suffix.length()) {
                return n.substring(0, n.length() - suffix.length());
            }
        }
        return null;
    }
}
