package org.wormsim.arch;

import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * What the compiled main classes reference, read from the constant pool of every class file (JVM
 * spec §4.4: class names, descriptors and signatures are all UTF-8 constants there). A package is
 * named by its whole path under {@code org/wormsim} ({@code physics}, {@code physics/ode}).
 */
final class PackageGraph {
    static final Path CLASSES = Path.of("target", "classes", "org", "wormsim");
    private static final Pattern OURS = Pattern.compile("org/wormsim/([a-z0-9_/]+)/[A-Z]");

    /** Every class file, with its package and every UTF-8 constant it holds. */
    record ClassFile(Path path, String pkg, List<String> constants) {
        /** The class file's path under {@code org/wormsim}, for messages. */
        String name() {
            return CLASSES.relativize(path).toString();
        }
    }

    private final List<ClassFile> classes;

    private PackageGraph(List<ClassFile> classes) {
        this.classes = classes;
    }

    static PackageGraph read() throws IOException {
        if (!Files.isDirectory(CLASSES)) {
            throw new IOException("compiled classes expected at " + CLASSES);
        }
        List<ClassFile> out = new ArrayList<>();
        try (Stream<Path> s = Files.walk(CLASSES)) {
            for (Path p : s.filter(x -> x.toString().endsWith(".class")).sorted().toList()) {
                out.add(new ClassFile(p, packageOf(p), constants(p)));
            }
        }
        return new PackageGraph(out);
    }

    List<ClassFile> classes() {
        return classes;
    }

    /** Every package that holds a class. */
    Set<String> packages() {
        Set<String> s = new TreeSet<>();
        classes.forEach(c -> s.add(c.pkg()));
        return s;
    }

    /** Package → the other packages of ours its classes reference. */
    Map<String, Set<String>> dependencies() {
        Map<String, Set<String>> g = new TreeMap<>();
        for (ClassFile c : classes) {
            Set<String> deps = g.computeIfAbsent(c.pkg(), k -> new TreeSet<>());
            for (String k : c.constants()) {
                Matcher m = OURS.matcher(k);
                while (m.find()) {
                    if (!m.group(1).equals(c.pkg())) {
                        deps.add(m.group(1));
                    }
                }
            }
        }
        return g;
    }

    /** {@code CLASS uses PREFIX} for every class of {@code pkg} that references a name starting with {@code prefix}. */
    List<String> uses(String pkg, String prefix) {
        List<String> out = new ArrayList<>();
        for (ClassFile c : classes) {
            if (c.pkg().equals(pkg) && c.constants().stream().anyMatch(k -> k.contains(prefix))) {
                out.add(c.name() + " uses " + prefix);
            }
        }
        return out;
    }

    private static String packageOf(Path cls) {
        Path dir = CLASSES.relativize(cls).getParent();
        if (dir == null) {
            return "";
        }
        List<String> names = new ArrayList<>();
        dir.forEach(p -> names.add(p.toString()));
        return String.join("/", names);
    }

    private static List<String> constants(Path cls) throws IOException {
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
