package org.wormsim.cli;

import org.wormsim.analyzer.NativeMemory;

/** Entry point of {@code java -jar wormsim.jar}: JavaCPP's settings first ({@link NativeMemory}), then the command. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        NativeMemory.configure(System.getProperties());
        System.exit(WormsimCommand.commandLine().execute(args));
    }
}
