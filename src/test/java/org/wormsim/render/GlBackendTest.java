package org.wormsim.render;

import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class GlBackendTest {
    @Test
    void missingOsmesaIsOneLineNamingThePackage() {
        String p = GlBackend.OSMESA.problem(lib -> false);
        assertTrue(p.contains("libosmesa6"), p);
        assertTrue(p.contains("xvfb"), p);
        assertTrue(p.lines().count() == 1, p);
    }

    @Test
    void missingLibGlUnderXNamesTheMesaPackages() {
        String p = GlBackend.X11.problem(lib -> false);
        assertTrue(p.contains("libgl1-mesa-dri"), p);
    }

    @Test
    void installedLibrariesAreNoProblem() {
        assertNull(GlBackend.OSMESA.problem(lib -> true));
        assertNull(GlBackend.X11.problem(lib -> true));
    }
}
