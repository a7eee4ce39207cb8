package org.wormsim.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.wormsim.io.BodyFile;
import org.wormsim.base.InputException;

/** Body files named on a command line: files, or folders holding {@code *.body.txt} (not recursive). */
final class BodyInputs {
    private BodyInputs() {
    }

    static List<Path> resolve(List<Path> args) {
        List<Path> out = new ArrayList<>();
        for (Path a : args) {
            if (Files.isDirectory(a)) {
                try (Stream<Path> s = Files.list(a)) {
                    List<Path> found = s.filter(p -> p.getFileName().toString().endsWith(BodyFile.SUFFIX)).sorted().toList();
                    if (found.isEmpty()) {
                        throw new InputException(a + ": folder holds no body file (*" + BodyFile.SUFFIX
                                + "); make them with 'wormsim analyze'");
                    }
                    out.addAll(found);
                } catch (IOException e) {
                    throw new InputException(a + ": cannot list folder: " + e.getMessage());
                }
            } else if (Files.isRegularFile(a)) {
                out.add(a);
            } else {
                throw new InputException(a + ": no such file or folder");
            }
        }
        return out;
    }

    /** The clip name of a body file: its file name without {@code .body.txt}. */
    static String stem(Path bodyFile) {
        String n = bodyFile.getFileName().toString();
        return n.endsWith(BodyFile.SUFFIX) ? n.substring(0, n.length() - BodyFile.SUFFIX.length()) : n;
    }
}
