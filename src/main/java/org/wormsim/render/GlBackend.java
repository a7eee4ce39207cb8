package org.wormsim.render;

import com.jme3.system.AppSettings;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.lwjgl.glfw.GLFW;

/**
 * Which OpenGL the offscreen and windowed modes use. On a machine without a GPU both run on Mesa's
 * software renderer: through an X server (a desktop, or Xvfb with llvmpipe) or, with no X server,
 * through GLFW's null platform and OSMesa. The choice is made from the environment; the system
 * property {@code wormsim.gl} ({@code x11} or {@code osmesa}) overrides it. One process should use
 * one backend: LWJGL loads its GL library once.
 */
public enum GlBackend {
    /** An X server with a GLX driver (Mesa llvmpipe under Xvfb, or a GPU). */
    X11,
    /** No X server: GLFW null platform, Mesa OSMesa, jME's OpenGL 2 renderer. */
    OSMESA;

    /** The OSMesa library LWJGL is pointed at. */
    public static final String OSMESA_LIBRARY = "libOSMesa.so.8";
    /** What to install for offscreen rendering without an X server (Debian/Ubuntu). */
    public static final String OSMESA_PACKAGE = "libosmesa6";
    /** What to install for a virtual X server with software GL (Debian/Ubuntu). */
    public static final String XVFB_PACKAGES = "xvfb libgl1-mesa-dri libglx-mesa0";

    private static final String[] LIB_DIRS = {"/usr/lib/x86_64-linux-gnu", "/usr/lib64", "/usr/lib",
        "/usr/local/lib", "/lib/x86_64-linux-gnu"};

    /**
     * The backend for offscreen rendering: the {@code wormsim.gl} property if set, else X11 when a
     * display is reachable and has GL, else OSMesa when its library is installed.
     *
     * @throws GlUnavailableException naming the packages to install when neither is usable
     */
    public static GlBackend forOffscreen() {
        String forced = System.getProperty("wormsim.gl");
        if (forced != null && !forced.isBlank()) {
            GlBackend b = parse(forced);
            b.requireInstalled();
            return b;
        }
        if (displayReachable() && findLibrary("libGL.so.1") != null) {
            return X11;
        }
        OSMESA.requireInstalled();
        return OSMESA;
    }

    /**
     * The backend for a window: always X11.
     *
     * @throws GlUnavailableException when no display is reachable or it has no GL
     */
    public static GlBackend forWindow() {
        if (!displayReachable()) {
            throw new GlUnavailableException("no X display (DISPLAY=" + System.getenv("DISPLAY")
                    + "): open a desktop session or run under xvfb-run (apt-get install " + XVFB_PACKAGES + ")");
        }
        X11.requireInstalled();
        return X11;
    }

    private static GlBackend parse(String s) {
        try {
            return valueOf(s.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new GlUnavailableException("wormsim.gl must be x11 or osmesa, got '" + s + "'");
        }
    }

    /** Throws {@link GlUnavailableException} naming the missing package when this backend cannot work here. */
    public void requireInstalled() {
        String p = problem(n -> findLibrary(n) != null);
        if (p != null) {
            throw new GlUnavailableException(p);
        }
    }

    /** What is missing for this backend, given which libraries are present; null when nothing is. */
    String problem(java.util.function.Predicate<String> libraryPresent) {
        if (this == OSMESA && !libraryPresent.test(OSMESA_LIBRARY)) {
            return "no OpenGL: " + OSMESA_LIBRARY + " not found; install " + OSMESA_PACKAGE + " (apt-get install "
                    + OSMESA_PACKAGE + "), or run under Xvfb (apt-get install " + XVFB_PACKAGES + ")";
        }
        if (this == X11 && !libraryPresent.test("libGL.so.1")) {
            return "no OpenGL: libGL.so.1 not found; install " + XVFB_PACKAGES + " (apt-get install " + XVFB_PACKAGES + ")";
        }
        return null;
    }

    /**
     * Prepares the process and the settings for this backend. For OSMesa it points LWJGL at the
     * OSMesa library (a process-wide system property, set once) and selects GLFW's null platform.
     */
    public AppSettings configure(AppSettings settings) {
        if (this == OSMESA) {
            if (System.getProperty("org.lwjgl.opengl.libname") == null) {
                System.setProperty("org.lwjgl.opengl.libname", OSMESA_LIBRARY);
            }
            GLFW.glfwInitHint(GLFW.GLFW_PLATFORM, GLFW.GLFW_PLATFORM_NULL);
            settings.setRenderer(AppSettings.LWJGL_OPENGL2);
        } else {
            if (GLFW.glfwPlatformSupported(GLFW.GLFW_PLATFORM_X11)) {
                GLFW.glfwInitHint(GLFW.GLFW_PLATFORM, GLFW.GLFW_PLATFORM_X11);
            }
            settings.setRenderer(AppSettings.LWJGL_OPENGL32);
        }
        return settings;
    }

    /** True when DISPLAY names a local X server whose socket exists, or a remote one. */
    static boolean displayReachable() {
        String d = System.getenv("DISPLAY");
        if (d == null || d.isBlank()) {
            return false;
        }
        if (!d.startsWith(":")) {
            return true;
        }
        String num = d.substring(1).split("\\.")[0];
        return Files.exists(Path.of("/tmp/.X11-unix/X" + num));
    }

    /** The first directory holding {@code name} among the system library directories and LD_LIBRARY_PATH. */
    static Path findLibrary(String name) {
        List<String> dirs = new ArrayList<>();
        String ld = System.getenv("LD_LIBRARY_PATH");
        if (ld != null) {
            dirs.addAll(List.of(ld.split(":")));
        }
        dirs.addAll(List.of(LIB_DIRS));
        for (String d : dirs) {
            if (!d.isEmpty() && Files.exists(Path.of(d, name))) {
                return Path.of(d, name);
            }
        }
        return null;
    }
}
