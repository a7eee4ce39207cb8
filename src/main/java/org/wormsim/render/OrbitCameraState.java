package org.wormsim.render;

import com.jme3.app.Application;
import com.jme3.input.InputManager;
import com.jme3.input.MouseInput;
import com.jme3.input.controls.ActionListener;
import com.jme3.input.controls.AnalogListener;
import com.jme3.input.controls.MouseAxisTrigger;
import com.jme3.input.controls.MouseButtonTrigger;
import com.jme3.math.FastMath;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;

/**
 * A camera orbiting a target point on the agar (z up): left drag orbits, right or middle drag pans
 * across the plane, the wheel zooms. When following, the target glides to the worm's centroid.
 */
final class OrbitCameraState extends BareAppState implements AnalogListener, ActionListener {
    private static final String[] MAPPINGS = {"orbit", "pan", "left", "right", "up", "down", "zoomIn", "zoomOut"};

    private final Vector3f target = new Vector3f();
    private final Vector3f follow = new Vector3f();
    private float distance = 2_500f;
    private float azimuth = -FastMath.HALF_PI;
    private float elevation = 0.9f;
    private boolean orbiting;
    private boolean panning;
    private boolean following = true;
    private Camera cam;

    boolean following() {
        return following;
    }

    void toggleFollow() {
        following = !following;
    }

    /** Where the camera should look when following, µm. */
    void followPoint(double x, double y) {
        follow.set((float) x, (float) y, 0f);
    }

    @Override
    protected void initialize(Application app) {
        cam = app.getCamera();
        cam.setFrustumPerspective(45f, (float) cam.getWidth() / cam.getHeight(), 5f, 200_000f);
        target.set(follow);
        InputManager in = app.getInputManager();
        in.addMapping("orbit", new MouseButtonTrigger(MouseInput.BUTTON_LEFT));
        in.addMapping("pan", new MouseButtonTrigger(MouseInput.BUTTON_RIGHT),
                new MouseButtonTrigger(MouseInput.BUTTON_MIDDLE));
        in.addMapping("left", new MouseAxisTrigger(MouseInput.AXIS_X, true));
        in.addMapping("right", new MouseAxisTrigger(MouseInput.AXIS_X, false));
        in.addMapping("up", new MouseAxisTrigger(MouseInput.AXIS_Y, false));
        in.addMapping("down", new MouseAxisTrigger(MouseInput.AXIS_Y, true));
        in.addMapping("zoomIn", new MouseAxisTrigger(MouseInput.AXIS_WHEEL, false));
        in.addMapping("zoomOut", new MouseAxisTrigger(MouseInput.AXIS_WHEEL, true));
        in.addListener(this, MAPPINGS);
        place();
    }

    @Override
    public void onAction(String name, boolean pressed, float tpf) {
        if ("orbit".equals(name)) {
            orbiting = pressed;
        } else if ("pan".equals(name)) {
            panning = pressed;
        }
    }

    @Override
    public void onAnalog(String name, float value, float tpf) {
        float dx = switch (name) {
            case "left" -> -value;
            case "right" -> value;
            default -> 0f;
        };
        float dy = switch (name) {
            case "up" -> value;
            case "down" -> -value;
            default -> 0f;
        };
        if ("zoomIn".equals(name)) {
            distance = Math.max(100f, distance * (1 - 0.1f * value));
        } else if ("zoomOut".equals(name)) {
            distance = Math.min(50_000f, distance * (1 + 0.1f * value));
        } else if (orbiting) {
            azimuth -= 2.5f * dx;
            elevation = FastMath.clamp(elevation - 2.5f * dy, 0.05f, FastMath.HALF_PI - 0.01f);
        } else if (panning) {
            following = false;
            float s = distance * 0.8f;
            Vector3f right = new Vector3f(-FastMath.sin(azimuth), FastMath.cos(azimuth), 0f);
            Vector3f fwd = new Vector3f(-FastMath.cos(azimuth), -FastMath.sin(azimuth), 0f);
            target.addLocal(right.mult(-dx * s)).addLocal(fwd.mult(-dy * s));
        }
    }

    @Override
    public void update(float tpf) {
        if (following) {
            target.interpolateLocal(follow, Math.min(1f, 4f * tpf));
        }
        place();
    }

    private void place() {
        float ce = FastMath.cos(elevation);
        Vector3f eye = target.add(distance * ce * FastMath.cos(azimuth), distance * ce * FastMath.sin(azimuth),
                distance * FastMath.sin(elevation));
        cam.setLocation(eye);
        cam.lookAt(target, Vector3f.UNIT_Z);
    }

    @Override
    protected void cleanup(Application app) {
        InputManager in = app.getInputManager();
        for (String m : MAPPINGS) {
            in.deleteMapping(m);
        }
        in.removeListener(this);
    }
}
