package org.wormsim.arch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Keeps the layers of docs/ARCHITECTURE.md, from the compiled classes ({@link PackageGraph}):
 * each engine library is referenced from its own package only; the ground floor references no
 * other package; the domain packages reference only the packages below them and no engine, video
 * library or GUI toolkit; frame I/O and the file formats know nothing of the analyzer; the two
 * physics engines sit behind the engine interface and apart from each other; the synthetic
 * microscope draws without jME; nothing but the command line knows picocli or the command line;
 * and the packages form no cycle.
 */
class PackageDependencyTest {
    private static final Map<String, List<String>> OWNERS = Map.of(
            "org/ode4j/", List.of("physics/ode"),
            "com/jme3/", List.of("render"),
            "org/lwjgl/", List.of("render"),
            "org/bytedeco/", List.of("video", "analyzer"),
            "picocli/", List.of("cli"));
    /** The domain packages and the only packages of ours each may reference. */
    private static final Map<String, Set<String>> DOMAIN = Map.of(
            "model", Set.of("base"),
            "skeleton", Set.of("base", "model"),
            "control", Set.of("base", "model"),
            "features", Set.of("base", "model", "skeleton"));
    private static final List<String> NO_GUI = List.of("org/ode4j/", "com/jme3/", "org/bytedeco/", "javax/swing/",
            "java/awt/", "org/jfree/", "picocli/");

    private static PackageGraph graph;

    @BeforeAll
    static void read() throws IOException {
        graph = PackageGraph.read();
    }

    @Test
    void engineLibrariesAreUsedOnlyByTheirOwnPackage() {
        List<String> violations = new ArrayList<>();
        OWNERS.forEach((prefix, owners) -> {
            for (String pkg : graph.packages()) {
                if (!owners.contains(pkg)) {
                    violations.addAll(graph.uses(pkg, prefix).stream().map(v -> v + " (only " + owners + " may)").toList());
                }
            }
        });
        assertEquals(List.of(), violations);
    }

    @Test
    void theGroundFloorReferencesNoOtherPackage() {
        assertEquals(Set.of(), graph.dependencies().get("base"));
    }

    @Test
    void domainPackagesReferenceOnlyTheFloorsBelowAndNoEngineVideoOrGui() {
        List<String> violations = new ArrayList<>();
        DOMAIN.forEach((pkg, allowed) -> {
            for (String dep : graph.dependencies().getOrDefault(pkg, Set.of())) {
                if (!allowed.contains(dep)) {
                    violations.add(pkg + " depends on " + dep + " (may: " + new TreeSet<>(allowed) + ")");
                }
            }
            for (String bad : NO_GUI) {
                violations.addAll(graph.uses(pkg, bad));
            }
        });
        assertEquals(List.of(), violations);
    }

    @Test
    void frameIoAndFileFormatsKnowNothingOfTheAnalyzer() {
        for (String pkg : List.of("video", "io", "wcon")) {
            assertTrue(!graph.dependencies().getOrDefault(pkg, Set.of()).contains("analyzer"),
                    pkg + " depends on analyzer: " + graph.dependencies().get(pkg));
        }
    }

    @Test
    void thePhysicsInterfaceKnowsNeitherEngineAndTheEnginesNotEachOther() {
        Map<String, Set<String>> d = graph.dependencies();
        assertEquals(Set.of("model"), d.get("physics"), "physics");
        assertTrue(!d.get("physics/planar").contains("physics/ode"), "planar depends on ode: " + d.get("physics/planar"));
        assertTrue(!d.get("physics/ode").contains("physics/planar"), "ode depends on planar: " + d.get("physics/ode"));
    }

    @Test
    void theMicroscopeDrawsWithoutTheJmeScene() {
        assertTrue(!graph.dependencies().get("microscope").contains("render"),
                "microscope depends on render: " + graph.dependencies().get("microscope"));
    }

    /** The batch layer runs items through interfaces and command lines: no engine, video, analysis, fit or command line. */
    @Test
    void batchReachesNoEngineVideoAnalyzerFitOrCli() {
        Set<String> deps = graph.dependencies().get("batch");
        for (String outer : List.of("physics", "physics/planar", "physics/ode", "render", "video", "analyzer", "headtag",
                "cli", "fit", "experiment", "clip", "microscope")) {
            assertTrue(!deps.contains(outer), "batch depends on " + outer + ": " + deps);
        }
        for (String bad : NO_GUI) {
            assertEquals(List.of(), graph.uses("batch", bad));
        }
    }

    @Test
    void nothingDependsOnTheCommandLine() {
        List<String> users = new ArrayList<>();
        graph.dependencies().forEach((pkg, deps) -> {
            if (deps.contains("cli")) {
                users.add(pkg);
            }
        });
        assertEquals(List.of(), users);
    }

    /** Tarjan's strongly connected components of the package graph: every one a single package. */
    @Test
    void packagesFormNoCycle() {
        List<Set<String>> cycles = new ArrayList<>();
        Map<String, Set<String>> g = graph.dependencies();
        Map<String, Integer> index = new HashMap<>();
        Map<String, Integer> low = new HashMap<>();
        Deque<String> stack = new ArrayDeque<>();
        for (String p : g.keySet()) {
            if (!index.containsKey(p)) {
                strongConnect(p, g, index, low, stack, cycles);
            }
        }
        assertEquals(List.of(), cycles);
    }

    private static void strongConnect(String v, Map<String, Set<String>> g, Map<String, Integer> index,
            Map<String, Integer> low, Deque<String> stack, List<Set<String>> cycles) {
        index.put(v, index.size());
        low.put(v, index.get(v));
        stack.push(v);
        for (String w : g.getOrDefault(v, Set.of())) {
            if (!index.containsKey(w)) {
                strongConnect(w, g, index, low, stack, cycles);
                low.put(v, Math.min(low.get(v), low.get(w)));
            } else if (stack.contains(w)) {
                low.put(v, Math.min(low.get(v), index.get(w)));
            }
        }
        if (low.get(v).equals(index.get(v))) {
            Set<String> scc = new TreeSet<>();
            String w;
            do {
                w = stack.pop();
                scc.add(w);
            } while (!w.equals(v));
            if (scc.size() > 1) {
                cycles.add(scc);
            }
        }
    }

    /**
     * docs/ARCHITECTURE.md draws the layers as floors, {@code N  pkg pkg …} from the top: a
     * package's floor is the length of the longest chain of uses below it (0 for one that uses
     * none of ours).
     */
    @Test
    void theDiagramShowsEachPackagesFloor() throws IOException {
        Map<String, Set<String>> g = graph.dependencies();
        Map<String, Integer> floors = new java.util.TreeMap<>();
        for (String p : g.keySet()) {
            floors.put(p, floor(p, g, new HashMap<>()));
        }
        String doc = Files.readString(Path.of("docs", "ARCHITECTURE.md"));
        int open = doc.indexOf("```\n") + 4;
        Map<String, Integer> drawn = new java.util.TreeMap<>();
        for (String line : doc.substring(open, doc.indexOf("```", open)).strip().split("\n")) {
            String[] w = line.trim().split("\\s+");
            for (int i = 1; i < w.length; i++) {
                drawn.put(w[i], Integer.parseInt(w[0]));
            }
        }
        assertEquals(floors, drawn);
    }

    private static int floor(String p, Map<String, Set<String>> g, Map<String, Integer> memo) {
        Integer known = memo.get(p);
        if (known != null) {
            assertTrue(known >= 0, "no floor: " + p + " is on a cycle (packagesFormNoCycle names it)");
            return known;
        }
        memo.put(p, -1);
        int f = 0;
        for (String q : g.getOrDefault(p, Set.of())) {
            f = Math.max(f, 1 + floor(q, g, memo));
        }
        memo.put(p, f);
        return f;
    }

    @Test
    void everyPackageHasPackageInfo() {
        for (String pkg : graph.packages()) {
            Path d = PackageGraph.CLASSES.resolve(pkg);
            assertTrue(Files.exists(d.resolve("package-info.class")) || Files.exists(
                    Path.of("src", "main", "java", "org", "wormsim").resolve(pkg).resolve("package-info.java")),
                    "package-info.java missing in " + pkg);
        }
    }
}
