package org.wormsim.render;

import com.jme3.app.Application;
import com.jme3.app.SimpleApplication;
import com.jme3.font.BitmapFont;
import com.jme3.font.BitmapText;
import com.jme3.math.ColorRGBA;
import java.util.Locale;
import org.wormsim.sim.RecentGait;

/**
 * The viewer's overlay: simulated time, playback speed, and the gait of the last
 * {@value SimulationState#GAIT_WINDOW_S} simulated seconds as the feature extractor measures it
 * (forward centroid speed, body-wave frequency, amplitude; "-" until half that span has been
 * simulated), then the key help.
 */
final class HudState extends BareAppState {
    static final String HELP = "P/Space pause   N step   +/- speed   F follow   "
            + "drag: left orbit, right pan   wheel zoom   Esc quit";

    private final SimulationState sim;
    private final OrbitCameraState camera;
    private BitmapText status;
    private BitmapText help;

    HudState(SimulationState sim, OrbitCameraState camera) {
        this.sim = sim;
        this.camera = camera;
    }

    @Override
    protected void initialize(Application app) {
        BitmapFont font = app.getAssetManager().loadFont("Interface/Fonts/Default.fnt");
        status = new BitmapText(font);
        status.setColor(ColorRGBA.White);
        help = new BitmapText(font);
        help.setColor(new ColorRGBA(0.85f, 0.85f, 0.85f, 1f));
        help.setText(HELP);
        int h = app.getCamera().getHeight();
        status.setLocalTranslation(10, h - 10, 0);
        help.setLocalTranslation(10, help.getLineHeight() + 10, 0);
        ((SimpleApplication) app).getGuiNode().attachChild(status);
        ((SimpleApplication) app).getGuiNode().attachChild(help);
    }

    /** The status line for the current state. */
    String text() {
        PlaybackClock c = sim.clock();
        RecentGait g = sim.gait();
        String s = String.format(Locale.ROOT,
                "t = %.3f s   playback x%s%s   speed %s um/s   frequency %s Hz   amplitude %s %%%s",
                sim.timeS(), trim(c.speed()), c.paused() ? " (paused)" : "", fmt(g.forwardSpeedUmPerS(), 1),
                fmt(g.frequencyHz(), 3), fmt(g.amplitudePercent(), 1), camera.following() ? "   following" : "");
        return sim.failure() == null ? s : s + "\nphysics stopped: " + sim.failure().getMessage();
    }

    @Override
    public void update(float tpf) {
        status.setText(text());
    }

    private static String fmt(double v, int digits) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%." + digits + "f", v);
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }

    @Override
    protected void cleanup(Application app) {
        status.removeFromParent();
        help.removeFromParent();
    }
}
