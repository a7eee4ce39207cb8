package org.wormsim.cli;

/** Entry point of {@code java -jar wormsim.jar}. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        System.exit(WormsimCommand.commandLine().execute(args));
    }
}
