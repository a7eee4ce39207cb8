package org.wormsim.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.wormsim.analyzer.AnalyzerConfig;
import org.wormsim.base.InputException;
import org.wormsim.batch.BatchFolder;
import org.wormsim.batch.BatchItem;
import org.wormsim.batch.BatchPlan;
import org.wormsim.batch.BatchRunner;
import org.wormsim.batch.BatchSummary;
import org.wormsim.clip.ClipAnalysis;
import org.wormsim.clip.ProgressLine;
import org.wormsim.sim.ProgressListener;
import org.wormsim.video.NativeLibraries;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code wormsim analyze INPUT... --out DIR}: video files or image folders to centre-line files,
 * WCON and optional overlays ({@link ClipAnalysis}). One input that fails exits 2 with one line;
 * in a batch each failure is reported, the others still run, and the exit code is 1.
 */
@Command(name = "analyze", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Turn worm videos or image folders into centre-line files (NAME.body.txt) and WCON.")
public final class AnalyzeCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "INPUT", description = "Video files or folders of PNG/JPEG/TIFF images.")
    private List<Path> inputs;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
    private Path out;

    @CommandLine.Mixin
    private AnalyzerOptions analyzer = new AnalyzerOptions();

    @Option(names = "--overlay", description = "Also write the frames with mask outline, centre line and ends drawn.")
    private boolean overlay;

    @Option(names = "--wcon-zip", description = "Write the WCON output zipped (NAME.wcon.zip), for large outputs.")
    private boolean wconZip;

    @Option(names = "--force", description = "Redo clips whose outputs are up to date.")
    private boolean force;

    @CommandLine.Mixin
    private SlurmCliOptions slurm = new SlurmCliOptions();

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (!slurm.slurm) {
            NativeLibraries.loadInBackground();
        }
        AnalyzerConfig cfg = analyzer.settings();
        PrintWriter stdout = spec.commandLine().getOut();
        ClipAnalysis.requireDistinctNames(inputs);
        if (slurm.slurm) {
            return submitToSlurm(stdout);
        }
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new InputException(out + ": --out must be a folder, this is a file");
        }
        PrintWriter stderr = spec.commandLine().getErr();
        ClipAnalysis analysis = new ClipAnalysis(cfg, overlay, wconZip, new ProgressLine(stderr, System.console() != null));
        List<BatchItem> items = new ArrayList<>();
        for (Path in : inputs) {
            items.add(analysis.item(in, out));
        }
        BatchRunner runner = new BatchRunner(stdout, stderr, ProgressListener.NONE);
        BatchRunner.Mode mode = force ? BatchRunner.Mode.FORCE : BatchRunner.Mode.SKIP_DONE;
        if (items.size() == 1) {
            try {
                runner.runSingle(items.get(0), mode);
            } catch (IOException e) {
                throw new InputException(inputs.get(0) + ": cannot write outputs to " + out + ": " + e.getMessage(), e);
            }
            return 0;
        }
        BatchSummary summary = runner.run(items, mode, 1);
        summary.print(stdout, "clips");
        return summary.exitCode();
    }

    /** One item per clip, each {@code analyze CLIP --out DIR} with the options given, as one SLURM array. */
    private int submitToSlurm(PrintWriter stdout) throws IOException {
        java.util.Set<String> ids = new java.util.HashSet<>();
        List<BatchPlan.PlanItem> items = new ArrayList<>();
        for (Path in : inputs) {
            List<String> args = new ArrayList<>(List.of("analyze", in.toString(), "--out", out.toString()));
            args.addAll(CommandArgs.given(spec, CommandArgs.BATCH));
            if (force) {
                args.add("--force");
            }
            items.add(new BatchPlan.PlanItem(BatchPlan.PlanItem.id(ClipAnalysis.baseName(in), ids), args, ""));
        }
        return SlurmSubmission.submit(out, "analyze", items, BatchFolder.Start.FORCE, slurm, stdout);
    }
}
