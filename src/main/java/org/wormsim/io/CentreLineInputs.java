package org.wormsim.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.wormsim.base.InputException;
import org.wormsim.base.IoProblem;

/** Centre-line files named on a command line: files, or folders holding {@code *.body.txt} (not recursive). */
public final class CentreLineInputs {
    private CentreLineInputs() {
    }

    public static List<Path> resolve(List<Path> args) {
        List<Path> out = new ArrayList<>();
        for (Path a : args) {
            if (Files.isDirectory(a)) {
                try (Stream<Path> s = Files.list(a)) {
                    List<Path> found = s.filter(p -> p.getFileName().toString().endsWith(CentreLineFile.SUFFIX)).sorted().toList();
                    if (found.isEmpty()) {
                        throw new InputException(a + ": folder holds no centre-line file (*" + CentreLineFile.SUFFIX
                                + "); make them with 'wormsim analyze'");
                    }
                    out.addAll(found);
                } catch (IOException e) {
                    throw new InputException(a + ": cannot list folder: " + e.getMessage());
                }
            } else if (Files.isRegularFile(a)) {
                out.add(a);
            } else {
                IoProblem.requireFileOrFolder(a);
                throw new InputException(a + ": no such file or folder");
            }
        }
        return out;
    }

    /** The clip name of a centre-line file: its file name without {@code .body.txt}. */
    public static String stem(Path file) {
        String n = file.getFileName().toString();
        return n.endsWith(CentreLineFile.SUFFIX) ? n.substring(0, n.length() - CentreLineFile.SUFFIX.length()) : n;
    }
}
