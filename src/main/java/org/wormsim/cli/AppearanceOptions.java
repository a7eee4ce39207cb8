package org.wormsim.cli;

import org.wormsim.base.InputException;
import org.wormsim.microscope.Appearance;
import picocli.CommandLine.Option;

/** How the synthetic microscope shows the worm and its field ({@code render}): body core, halo, illumination. */
final class AppearanceOptions {
    @Option(names = "--core-width", defaultValue = "0", paramLabel = "F", description = "A lighter body core inside a"
            + " dark rim, its width a fraction F of the body's (0: none, default; e.g. 0.6).")
    private double coreWidth;

    @Option(names = "--core-grey", defaultValue = "0.75", paramLabel = "G", description = "Grey of the body core,"
            + " 0 black .. 1 white (default ${DEFAULT-VALUE}; the agar is about 0.80, the rim 0.22).")
    private double coreGrey;

    @Option(names = "--halo", defaultValue = "0", paramLabel = "UM", description = "A light halo this many µm wide"
            + " around the body (default 0: none).")
    private double haloUm;

    @Option(names = "--halo-grey", defaultValue = "0.92", paramLabel = "G", description = "Grey of the halo (default ${DEFAULT-VALUE}).")
    private double haloGrey;

    @Option(names = "--vignette", defaultValue = "0.18", paramLabel = "V", description = "Illumination falling by this"
            + " fraction toward the corners (default ${DEFAULT-VALUE}).")
    private double vignette;

    @Option(names = "--tilt", defaultValue = "0.10", paramLabel = "T", description = "Illumination changing by this"
            + " fraction from one side to the other (default ${DEFAULT-VALUE}).")
    private double tilt;

    /** The appearance the options give; an error says the ranges. */
    Appearance appearance() {
        try {
            return new Appearance(coreWidth, coreGrey, haloUm, haloGrey, vignette, tilt);
        } catch (IllegalArgumentException e) {
            throw new InputException("render: " + e.getMessage() + " (core width 0..0.9, greys in (0, 1),"
                    + " halo >= 0 µm, vignette and tilt in [0, 1))");
        }
    }
}
