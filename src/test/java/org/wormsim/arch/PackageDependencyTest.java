package org.wormsim.arch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Keeps dependencies pointing inward, by reading the constant pool of every compiled class (JVM
 * spec §4.4): each engine library is referenced from its own packages only (ode4j from
 * {@code physics/ode}, JavaCV/OpenCV from {@code video} and {@code analyzer}), the domain packages
 * reference no engine, no video library and no GUI toolkit (so {@code model}, {@code control},
 * {@code skeleton}, {@code features}, {@code sim} and {@code headtag}, among all others, never touch
 * JavaCV), and the physics interface and its two engines do not know each other. A package is named
 * by its whole path under {@code org/wormsim} ({@code physics}, {@code physics/ode}); a rule on an
 * outer package such as {@code physics} covers its sub-packages too.
 */
class PackageDependencyTest {
    private static final Path CLASSES = Path.of("target", "classes", "org", "wormsim");
    private static final Map<String, List<String>> OWNERS = Map.of(
            "org/ode4j/", List.of("physics/ode"),
            "com/jme3/", List.of("render"),
            "org/bytedeco/", List.of("video", "analyzer"));
    private static final List<String> INWARD = List.of("model", "control", "skeleton", "features");
    private static final List<String> FORBIDDEN_INWARD = List.of("org/ode4j/", "com/jme3/", "org/bytedeco/",
            "javax/swing/", "java/awt/", "org/jfree/", "picocli/");

    @Test
    void engineLibrariesAreUsedOnlyByTheirOwnPackage() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path cls : classFiles()) {
            String pkg = packageOf(cls);
            for (String ref : referencedNames(cls)) {
                OWNERS.forEach((prefix, owners) -> {
                    if (ref.contains(prefix) && !owners.contains(pkg)) {
                        violations.add(CLASSES.relativize(cls) + " uses " + prefix + " (only " + owners + " may)");
                    }
                });
            }
        }
        assertEquals(List.of(), violations.stream().distinct().toList());
    }

    @Test
    void domainPackagesKnowNoEngineVideoOrGui() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path cls : classFiles()) {
            String pkg = packageOf(cls);
            if (!INWARD.contains(pkg)) {
                continue;
            }
            for (String ref : referencedNames(cls)) {
                for (String bad : FORBIDDEN_INWARD) {
                    if (ref.contains(bad)) {
                        violations.add(CLASSES.relativize(cls) + " uses " + bad);
                    }
                }
                for (String outer : List.of("physics", "render", "video", "analyzer", "headtag", "report", "cli", "sim", "batch")) {
                    if (ref.contains("org/wormsim/" + outer + "/")) {
                        violations.add(CLASSES.relativize(cls) + " depends on outer package " + outer);
                    }
                }
            }
        }
        assertEquals(List.of(), violations.stream().distinct().toList());
    }

    /**
     * The batch layer runs items through interfaces and command lines: it may use sim, model, io,
     * features and report, but no engine, video or analysis internals, and not the command line.
     */
    @Test
    void batchReachesNoEngineVideoAnalyzerOrCli() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path cls : classFiles()) {
            if (!packageOf(cls).equals("batch")) {
                continue;
            }
            for (String ref : referencedNames(cls)) {
                for (String bad : List.of("org/ode4j/", "com/jme3/", "org/bytedeco/", "javax/swing/", "picocli/")) {
                    if (ref.contains(bad)) {
                        violations.add(CLASSES.relativize(cls) + " uses " + bad);
                    }
                }
                for (String outer : List.of("physics", "render", "video", "analyzer", "headtag", "cli", "fit", "experiment")) {
                    if (ref.contains("org/wormsim/" + outer + "/")) {
                        violations.add(CLASSES.relativize(cls) + " depends on " + outer);
                    }
                }
            }
        }
        assertEquals(List.of(), violations.stream().distinct().toList());
    }

    /**
     * The synthetic microscope draws through its own {@code TopDownRenderer} interface: it references
     * no jME or GL binding, and not the {@code render} package that implements the interface.
     */
    @Test
    void microscopeReachesNoJmeNorRender() throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path cls : classFiles()) {
            if (!packageOf(cls).equals("microscope")) {
                continue;
            }
            for (String ref : referencedNames(cls)) {
                for (String bad : List.of("com/jme3/", "org/lwjgl/", "org/wormsim/render/")) {
                    if (ref.contains(bad)) {
                        violations.add(CLASSES.relativize(cls) + " uses " + bad);
                    }
                }
            }
        }
        assertEquals(List.of(), violations.stream().distinct().toList());
    }

    /** ode4j is referenced from {@code physics/ode}, and from nowhere else. */
    @Test
    void ode4jIsReferencedOnlyFromPhysicsOde() throws IOException {
        Set<String> users = new TreeSet<>();
        for (Path cls : classFiles()) {
            if (referencedNames(cls).stream().anyMatch(r -> r.contains("org/ode4j/"))) {
                users.add(packageOf(cls));
            }
        }
        assertEquals(Set.of("physics/ode"), users, "packages that reference org/ode4j");
    }

    /** The engine interface package references neither engine (the factory that picks one lives in sim). */
    @Test
    void physicsInterfaceKnowsNeitherEngine() throws IOException {
        assertEquals(List.of(), references("physics", List.of("physics/planar", "physics/ode")));
    }

    /** The planar engine and the 3D engine share only the physics package, never each other. */
    @Test
    void theTwoEnginesDoNotReferenceEachOther() throws IOException {
        List<String> violations = new ArrayList<>(references("physics/planar", List.of("physics/ode")));
        violations.addAll(references("physics/ode", List.of("physics/planar")));
        assertEquals(List.of(), violations);
    }

    @Test
    void everyPackageHasPackageInfo() throws IOException {
        Set<String> packages = new TreeSet<>();
        for (Path cls : classFiles()) {
            packages.add(packageOf(cls));
        }
        for (String pkg : packages) {
            Path d = CLASSES.resolve(pkg);
            assertTrue(Files.exists(d.resolve("package-info.class")) || Files.exists(
                    Path.of("src", "main", "java", "org", "wormsim").resolve(pkg).resolve("package-info.java")),
                    "package-info.java missing in " + pkg);
        }
    }

    /** Where classes of package {@code pkg} (exactly) reference one of the packages {@code targets}. */
    private static List<String> references(String pkg, List<String> targets) throws IOException {
        List<String> violations = new ArrayList<>();
        for (Path cls : classFiles()) {
            if (!packageOf(cls).equals(pkg)) {
                continue;
            }
            for (String ref : referencedNames(cls)) {
                for (String target : targets) {
                    if (ref.contains("org/wormsim/" + target + "/")) {
                        violations.add(CLASSES.relativize(cls) + " depends on " + target);
                    }
                }
            }
        }
        return violations.stream().distinct().toList();
    }

    private static List<Path> classFiles() throws IOException {
        assertTrue(Files.isDirectory(CLASSES), "compiled classes expected at " + CLASSES);
        try (Stream<Path> s = Files.walk(CLASSES)) {
            return s.filter(p -> p.toString().endsWith(".class")).sorted().toList();
        }
    }

    /** The class's package as its whole path under {@code org/wormsim}, e.g. {@code physics/ode}. */
    private static String packageOf(Path cls) {
        Path dir = CLASSES.relativize(cls).getParent();
        if (dir == null) {
            return "";
        }
        List<String> names = new ArrayList<>();
        dir.forEach(p -> names.add(p.toString()));
        return String.join("/", names);
    }

    /** Every UTF-8 constant of a class file: class names, descriptors and signatures among them. */
    static List<String> referencedNames(Path cls) throws IOException {
        List<String> out = new ArrayList<>();
        try (InputStream raw = Files.newInputStream(cls); DataInputStream in = new DataInputStream(raw)) {
            in.readInt();
            in.readUnsignedShort();
            in.readUnsignedShort();
            int count = in.readUnsignedShort();
            for (int i = 1; i < count; i++) {
                int tag = in.readUnsignedByte();
                switch (tag) {
                    case 1 -> out.add(in.readUTF());
                    case 3, 4 -> in.readInt();
                    case 5, 6 -> {
                        in.readLong();
                        i++;
                    }
                    case 7, 8, 16, 19, 20 -> in.readUnsignedShort();
                    case 9, 10, 11, 12, 17, 18 -> in.readInt();
                    case 15 -> {
                        in.readUnsignedByte();
                        in.readUnsignedShort();
                    }
                    default -> throw new IOException(cls + ": unknown constant pool tag " + tag);
                }
            }
        }
        return out;
    }
}
