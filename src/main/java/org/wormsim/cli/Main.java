package org.wormsim.cli;

import org.wormsim.analyzer.NativeMemory;
import org.wormsim.base.ExitCode;

/** Entry point of {@code java -jar wormsim.jar}: JavaCPP's settings first ({@link NativeMemory}), then the command. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        NativeMemory.configure(System.getProperties());
        javax.imageio.ImageIO.setUseCache(false); // PNGs are built in memory: no cache file to fail on a full disk
        int code;
        try {
            code = WormsimCommand.commandLine().execute(args);
        } catch (OutOfMemoryError e) {
            System.err.println("wormsim: " + WormsimCommand.outOfMemory());
            code = ExitCode.USAGE.code();
        }
        System.exit(code);
    }
}
