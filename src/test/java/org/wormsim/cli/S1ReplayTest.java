package org.wormsim.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.wormsim.base.Json;
import org.wormsim.clip.ClipPipeline;
import org.wormsim.io.ModelConfigs;
import org.wormsim.model.WormConfig;
import org.wormsim.replay.PathComparison;
import org.wormsim.replay.ReplayInput;
import org.wormsim.replay.ReplayRun;

/**
 * The replay of S1 against its real path (docs/VALIDATION.md, "Replay of S1"): the shared clip
 * analysed with stage motion, its head tagged automatically and cut into skeletons, then its
 * postures (and ElegansBot's kymogram of the same 600 frames) driven through the planar engine.
 * Distances are centroid distances in body lengths after the best rigid alignment, as ElegansBot's
 * 0.12 L mean and 0.23 L at the end were measured. Every figure is printed.
 */
class S1ReplayTest {
    private static final Path S1 = Path.of("data/broekmans-omega-turn/Video_S1_omega_turn.avi");
    private static final Path KYMOGRAM = Path.of("data/broekmans-omega-turn/kymogram_omega-turn.csv");
    @TempDir
    static Path dir;
    private static Path skeleton;

    @BeforeAll
    static void analyseS1() {
        ClipPipeline.run(dir, S1, ClipPipeline.settings("input.roi=25,61,691,515", "stage.mode=on"), ClipPipeline.table1());
        skeleton = dir.resolve("sk").resolve("Video_S1_omega_turn.skeleton.csv");
    }

    private static JsonNode replay(String name, String... extra) throws Exception {
        Path out = dir.resolve(name);
        List<String> a = new java.util.ArrayList<>(List.of("simulate", "--replay", skeleton.toString(), "--quiet",
                "--out", out.toString()));
        a.addAll(List.of(extra));
        CliRun r = CliRun.of(a.toArray(String[]::new));
        assertEquals(0, r.exit(), r.err());
        JsonNode o = Json.mapper().readTree(out.resolve("run.json").toFile()).path("options");
        System.out.printf("S1 replayed, %s: mean %.3f L, at the end %.3f L after the best rigid alignment (as placed"
                + " %.3f L, %.3f L)%n", name, o.path("pathErrorAlignedMeanBodyLengths").asDouble(),
                o.path("pathErrorAlignedEndBodyLengths").asDouble(), o.path("pathErrorMeanBodyLengths").asDouble(),
                o.path("pathErrorEndBodyLengths").asDouble());
        return o;
    }

    @Test
    void theAgarsAnisotropyIsWhatCarriesS1AlongItsPath() throws Exception {
        double agar = replay("default-agar").path("pathErrorAlignedMeanBodyLengths").asDouble();
        double isotropic = replay("isotropic", "--set", "environment.film.axialDragNsPerM2=0.22")
                .path("pathErrorAlignedMeanBodyLengths").asDouble();
        assertTrue(agar < 0.5 * isotropic, "default agar " + agar + " L, isotropic drag " + isotropic + " L");
        replay("paper-friction", "--preset", "paper");
        replay("n2-agar-friction", "--preset", "n2-agar");
    }

    @Test
    void withTheAgarFittedToS1sPathTheReplayIsAsCloseAsElegansBot() throws Exception {
        Path fit = dir.resolve("fit");
        CliRun r = CliRun.of("fit", "--target", skeleton.toString(), "--motion", "path", "--no-default-free",
                "--free", "environment.film.axialDragNsPerM2=0.00022:0.22:log", "--evaluations", "40", "--seed", "1",
                "--out", fit.toString());
        assertEquals(0, r.exit(), r.err());
        WormConfig fitted = ModelConfigs.loader().load(fit.resolve("fitted.json"), List.of());
        System.out.printf("S1 path fit: axial drag %.5f N·s/m² (lateral %.3f: anisotropy %.1f)%n",
                fitted.environment().film().axialDragNsPerM2(), fitted.environment().film().lateralDragNsPerM2(),
                fitted.environment().film().lateralDragNsPerM2() / fitted.environment().film().axialDragNsPerM2());
        JsonNode o = replay("fitted-agar", "--config", fit.resolve("fitted.json").toString());
        Path csv = dir.resolve("fitted-agar").resolve(ReplayRun.PATH_CSV);
        assertTrue(o.path("pathErrorAlignedMeanBodyLengths").asDouble() <= 0.12, o.toString());
        assertTrue(o.path("pathErrorAlignedEndBodyLengths").asDouble() <= 0.25, o.toString());
        assertTrue(java.nio.file.Files.exists(csv));
    }

    @Test
    void elegansBotsKymogramReplayedOnTheDefaultAgarAgainstS1sPath() {
        WormConfig c = ModelConfigs.defaults();
        ReplayInput real = ReplayInput.read(skeleton, Double.NaN);
        ReplayRun.Measured m = ReplayRun.replay(c, ReplayInput.read(KYMOGRAM, real.fps()), f -> { });
        PathComparison p = PathComparison.of(real.centroids().subList(0, m.simPath().size()), m.simPath(), true);
        System.out.printf("ElegansBot's kymogram of S1 replayed on the default agar: mean %.3f L, at the end %.3f L"
                + " after the best rigid alignment%s%n", p.meanAlignedL(), p.endAlignedL(), p.mirrorUsed() ? " (mirrored)" : "");
        assertEquals(600, m.simPath().size());
        assertTrue(p.meanAlignedL() < 0.5, "mean " + p.meanAlignedL());
    }
}
