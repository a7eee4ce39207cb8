package org.wormsim.batch;

import java.io.File;
import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.List;

/**
 * How a SLURM array task starts wormsim: the java of the JVM that submitted it, headless, with the
 * same jar, or with the same class path made absolute (a task starts in the batch folder).
 */
public final class TaskLauncher {
    private TaskLauncher() {
    }

    /** The command that runs {@code main} in a task: this JVM's java with its jar (or this class path). */
    public static List<String> of(Class<?> main) {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String self;
        try {
            self = Path.of(main.getProtectionDomain().getCodeSource().getLocation().toURI()).toString();
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
        return self.endsWith(".jar") ? List.of(java, "-Djava.awt.headless=true", "-jar", self)
                : List.of(java, "-Djava.awt.headless=true", "-cp", absolute(System.getProperty("java.class.path")),
                        main.getName());
    }

    /** A class path with every entry absolute (a task starts in the batch folder). */
    private static String absolute(String classPath) {
        StringBuilder b = new StringBuilder();
        for (String e : classPath.split(File.pathSeparator)) {
            if (!e.isEmpty()) {
                b.append(b.length() > 0 ? File.pathSeparator : "").append(Path.of(e).toAbsolutePath());
            }
        }
        return b.toString();
    }
}
