package org.wormsim.microscope;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.wormsim.io.SkeletonFile;
import org.wormsim.skeleton.SkeletonSeries;

/**
 * Measurement harness (not a unit test): scores an {@code analyze} folder of a plate that {@code
 * render --worms N} made against the render's ground truth, as {@link PlateAnalysisTest} scores its
 * plates (worms found, swaps, the median point error of Table 1 points over frames where the worms
 * are apart). Usage, from the repository root:
 *
 * <pre>
 * mvn -q -B -o test-compile
 * java -cp target/test-classes:target/wormsim.jar org.wormsim.microscope.PlateScoreProbe \
 *     CLIP_WITHOUT_EXTENSION ANALYSIS_FOLDER WORMS UM_PER_PX
 * </pre>
 *
 * The truth is {@code CLIP.worm1.skeleton.csv} … {@code CLIP.wormN.skeleton.csv}, the render's files.
 */
public final class PlateScoreProbe {
    private PlateScoreProbe() {
    }

    public static void main(String[] args) {
        Path clip = Path.of(args[0]);
        List<SkeletonSeries> truth = new ArrayList<>();
        for (int w = 1; w <= Integer.parseInt(args[2]); w++) {
            truth.add(SkeletonFile.read(Path.of(args[0] + ".worm" + w + ".skeleton.csv")));
        }
        System.out.println(PlateAnalysisTest.score(truth, Path.of(args[1]), clip.getFileName().toString(),
                PlateAnalysisTest.WIDTH_UM / Double.parseDouble(args[3])));
    }
}
