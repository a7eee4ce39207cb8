package org.wormsim.cli;

import java.io.PrintWriter;
import java.util.function.Function;
import org.wormsim.base.ExitCode;
import org.wormsim.base.ImageSize;
import org.wormsim.base.IoProblem;
import org.wormsim.base.UserException;
import org.wormsim.base.Version;
import org.wormsim.model.Engine;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The top-level {@code wormsim} command; maps user errors to exit code 2 and one line on stderr. */
@Command(name = "wormsim", mixinStandardHelpOptions = true, versionProvider = WormsimCommand.VersionProvider.class,
        description = "C. elegans crawling simulator and worm video analyzer.",
        subcommands = {SimulateCommand.class, AnalyzeCommand.class,
            TagCommand.class, SkeletonizeCommand.class, FeaturesCommand.class, CompareCommand.class, FitCommand.class, ExperimentCommand.class,
            SweepCommand.class, JobsCommand.class, TaskCommand.class,
            ViewCommand.class, RenderCommand.class,
            BenchCommand.class, CommandLine.HelpCommand.class})
public final class WormsimCommand implements Runnable {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "a subcommand is required");
    }

    /** A configured command line: user errors print one line and exit 2, bugs keep their trace. */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new WormsimCommand());
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.registerConverter(Engine.class, converter(Engine::named));
        cl.registerConverter(ImageSize.class, converter(ImageSize::parse));
        cl.setExecutionExceptionHandler(WormsimCommand::handle);
        cl.setParameterExceptionHandler((ex, args) -> {
            PrintWriter err = ex.getCommandLine().getErr();
            err.println("wormsim: " + ex.getMessage());
            err.println("Try '" + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help' for usage.");
            err.flush();
            return ExitCode.USAGE.code();
        });
        return cl;
    }

    /** A picocli converter from a parser whose {@link IllegalArgumentException} says what is expected. */
    private static <T> CommandLine.ITypeConverter<T> converter(Function<String, T> parse) {
        return s -> {
            try {
                return parse.apply(s);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        };
    }

    /** Runs one wormsim command line in this process, with its own output and error writers. */
    static int runInProcess(java.util.List<String> args, PrintWriter out, PrintWriter err) {
        CommandLine cl = commandLine();
        cl.setOut(out);
        cl.setErr(err);
        return cl.execute(args.toArray(String[]::new));
    }

    private static int handle(Exception ex, CommandLine cl, CommandLine.ParseResult parsed) {
        PrintWriter err = cl.getErr();
        UserException user = java.util.stream.Stream.iterate((Throwable) ex, t -> t != null, Throwable::getCause)
                .filter(UserException.class::isInstance).map(UserException.class::cast).findFirst()
                .orElseGet(() -> IoProblem.asUserError(ex).orElse(null));
        String oom = java.util.stream.Stream.iterate((Throwable) ex, t -> t != null, Throwable::getCause)
                .anyMatch(OutOfMemoryError.class::isInstance) ? outOfMemory() : null;
        if (user != null || oom != null) {
            err.println("wormsim: " + (user != null ? user.getMessage() : oom));
            err.flush();
            return user != null ? user.exitCode().code() : ExitCode.USAGE.code();
        }
        err.println("wormsim: internal error (a bug; please report it with the trace below, the command and"
                + " `wormsim --version`): " + ex);
        ex.printStackTrace(err);
        err.flush();
        return ExitCode.INTERNAL.code();
    }

    /** What to say when the heap ran out: the input or the settings are too large for it. */
    static String outOfMemory() {
        return "out of memory: this input or these settings need more than the " + Runtime.getRuntime().maxMemory() / (1 << 20)
                + " MB of heap this JVM may use (give it more: java -Xmx8g -jar wormsim.jar …)";
    }

    /** Reports the build's version. */
    static final class VersionProvider implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {"wormsim " + Version.get()};
        }
    }
}
