package org.wormsim.render;

import com.jme3.asset.AssetManager;
import com.jme3.light.AmbientLight;
import com.jme3.light.DirectionalLight;
import com.jme3.material.Material;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.shape.Box;
import com.jme3.scene.shape.Cylinder;
import com.jme3.scene.shape.Quad;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.util.SplittableRandom;
import org.wormsim.microscope.Appearance;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * The world a camera looks at: the worm as one box per segment (length l_i, cross-section 2r_i, as
 * in the model) lying on a textured agar plane z = 0. Seen through the microscope, a vertical disc
 * at each joint fills the wedge the two boxes leave on the outside of a bend, so the silhouette is a
 * smooth body, as a real worm's is. Scene units are µm, z up. The scene only
 * mirrors {@link BodyState} snapshots; it never advances anything itself.
 */
final class WormScene {
    /** How the scene is drawn. */
    enum Style {
        /** Flat, unlit: a dark worm on light agar, as seen in transmitted light from above. */
        MICROSCOPE,
        /** Lit and coloured, for a person watching in 3D. */
        VIEWER
    }

    /** Side of the agar plane, µm. */
    static final float PLATE_UM = 60_000f;
    /** Side of one repeat of the agar texture, µm. */
    private static final float TILE_UM = 2_000f;
    private static final int TEXTURE_PX = 512;
    /** Specks in one tile of the agar texture. */
    static final int SPECKS = 3000;

    private final Node root = new Node("worm-scene");
    private final Node worm = new Node("worm");
    private final Geometry[] segments;
    /** Microscope style only: a vertical disc at each joint filling the wedge between two boxes. */
    private final Geometry[] joints;
    /** Microscope style with a body core: a lighter flat box (and disc) on top of each inner segment (joint). */
    private final Geometry[] cores;
    private final Geometry[] coreJoints;
    /** Microscope style with a halo: a light flat box (and disc) under each segment (joint), wider than the body. */
    private final Geometry[] halos;
    private final Geometry[] haloJoints;
    private final float coreLift;

    /**
     * @param seed seeds the agar texture, so that renders are reproducible
     */
    WormScene(AssetManager assets, Body body, Style style, long seed) {
        this(assets, body, style, seed, Appearance.standard());
    }

    /**
     * @param seed seeds the agar texture, so that renders are reproducible
     * @param look body core and halo (microscope style only)
     */
    WormScene(AssetManager assets, Body body, Style style, long seed, Appearance look) {
        segments = new Geometry[body.segmentCount()];
        float body0 = (float) Appearance.WORM_GREY;
        Material wormMat = material(assets, style, style == Style.MICROSCOPE
                ? new ColorRGBA(body0, body0, body0, 1f) : new ColorRGBA(0.85f, 0.62f, 0.45f, 1f));
        Material headMat = style == Style.MICROSCOPE ? wormMat
                : material(assets, style, new ColorRGBA(0.95f, 0.35f, 0.25f, 1f));
        for (int i = 0; i < segments.length; i++) {
            float hl = (float) body.segment(i).lengthUm() / 2f;
            float r = (float) body.segment(i).radiusUm();
            Geometry g = new Geometry("S" + (i + 1), new Box(hl, r, r));
            g.setMaterial(i == 0 ? headMat : wormMat);
            segments[i] = g;
            worm.attachChild(g);
        }
        joints = new Geometry[style == Style.MICROSCOPE ? body.jointCount() : 0];
        for (int k = 0; k < joints.length; k++) {
            float r = (float) Math.min(body.segment(k).radiusUm(), body.segment(k + 1).radiusUm());
            Geometry g = new Geometry("J" + (k + 1), new Cylinder(2, 24, r, 2 * r, true));
            g.setMaterial(wormMat);
            joints[k] = g;
            worm.attachChild(g);
        }
        boolean micro = style == Style.MICROSCOPE;
        int n = body.segmentCount();
        float maxR = 0;
        for (int i = 0; i < n; i++) {
            maxR = Math.max(maxR, (float) body.segment(i).radiusUm());
        }
        coreLift = 2 * maxR + 1;
        cores = new Geometry[micro && look.hasCore() ? n : 0];
        coreJoints = new Geometry[cores.length > 0 ? body.jointCount() : 0];
        Material coreMat = material(assets, style, grey(look.coreGrey()));
        float f = (float) look.coreWidthFraction();
        for (int i = 1; i < cores.length - 1; i++) {
            float r = f * (float) body.segment(i).radiusUm();
            cores[i] = flat("C" + (i + 1), (float) body.segment(i).lengthUm() / 2f, r, coreMat);
        }
        for (int k = 1; k < coreJoints.length - 1; k++) {
            float r = f * (float) Math.min(body.segment(k).radiusUm(), body.segment(k + 1).radiusUm());
            coreJoints[k] = disc("CJ" + (k + 1), r, coreMat);
        }
        halos = new Geometry[micro && look.hasHalo() ? n : 0];
        haloJoints = new Geometry[halos.length > 0 ? body.jointCount() : 0];
        Material haloMat = material(assets, style, grey(look.haloGrey()));
        float h = (float) look.haloUm();
        for (int i = 0; i < halos.length; i++) {
            halos[i] = flat("H" + (i + 1), (float) body.segment(i).lengthUm() / 2f + h,
                    (float) body.segment(i).radiusUm() + h, haloMat);
        }
        for (int k = 0; k < haloJoints.length; k++) {
            float r = (float) Math.min(body.segment(k).radiusUm(), body.segment(k + 1).radiusUm()) + h;
            haloJoints[k] = disc("HJ" + (k + 1), r, haloMat);
        }
        for (Geometry[] gs : new Geometry[][] {cores, coreJoints, halos, haloJoints}) {
            for (Geometry g : gs) {
                if (g != null) {
                    worm.attachChild(g);
                }
            }
        }
        root.attachChild(worm);
        root.attachChild(agar(assets, style, seed));
        if (style == Style.VIEWER) {
            DirectionalLight sun = new DirectionalLight(new Vector3f(-0.4f, -0.3f, -1f).normalizeLocal(),
                    ColorRGBA.White.mult(0.8f));
            root.addLight(sun);
            root.addLight(new AmbientLight(ColorRGBA.White.mult(0.35f)));
        }
    }

    /** The node to attach under a viewport's root. */
    Node node() {
        return root;
    }

    /** Moves every segment box to its pose in {@code s}. */
    void mirror(BodyState s) {
        if (s.segmentCount() != segments.length) {
            throw new IllegalArgumentException("state has " + s.segmentCount() + " segments, scene " + segments.length);
        }
        for (int i = 0; i < segments.length; i++) {
            segments[i].setLocalTranslation((float) s.pose(i, 0), (float) s.pose(i, 1), (float) s.pose(i, 2));
            segments[i].setLocalRotation(new Quaternion((float) s.pose(i, 4), (float) s.pose(i, 5),
                    (float) s.pose(i, 6), (float) s.pose(i, 3)));
        }
        for (int k = 0; k < joints.length; k++) {
            float r = ((Cylinder) joints[k].getMesh()).getRadius();
            joints[k].setLocalTranslation((float) s.point(k + 1, 0), (float) s.point(k + 1, 1), r);
        }
        placeFlat(cores, s, coreLift);
        placeFlat(halos, s, HALO_LIFT);
        for (int k = 0; k < coreJoints.length; k++) {
            if (coreJoints[k] != null) {
                coreJoints[k].setLocalTranslation((float) s.point(k + 1, 0), (float) s.point(k + 1, 1), coreLift);
            }
        }
        for (int k = 0; k < haloJoints.length; k++) {
            haloJoints[k].setLocalTranslation((float) s.point(k + 1, 0), (float) s.point(k + 1, 1), HALO_LIFT);
        }
    }

    /** Height of the halo above the agar, µm: below the body, above the plate. */
    private static final float HALO_LIFT = 0.3f;

    /** Lays flat boxes over (or under) their segments: the segment's position and heading, at height {@code z}. */
    private static void placeFlat(Geometry[] flat, BodyState s, float z) {
        for (int i = 0; i < flat.length; i++) {
            if (flat[i] != null) {
                flat[i].setLocalTranslation((float) s.pose(i, 0), (float) s.pose(i, 1), z);
                flat[i].setLocalRotation(new Quaternion((float) s.pose(i, 4), (float) s.pose(i, 5),
                        (float) s.pose(i, 6), (float) s.pose(i, 3)));
            }
        }
    }

    private static Geometry flat(String name, float halfLength, float halfWidth, Material m) {
        Geometry g = new Geometry(name, new Box(halfLength, halfWidth, 0.1f));
        g.setMaterial(m);
        return g;
    }

    /** A flat disc (a short vertical cylinder: jME's cylinder axis is z). */
    private static Geometry disc(String name, float r, Material m) {
        Geometry g = new Geometry(name, new Cylinder(2, 24, r, 0.2f, true));
        g.setMaterial(m);
        return g;
    }

    private static ColorRGBA grey(double v) {
        return new ColorRGBA((float) v, (float) v, (float) v, 1f);
    }

    private static Material material(AssetManager assets, Style style, ColorRGBA colour) {
        if (style == Style.MICROSCOPE) {
            Material m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
            m.setColor("Color", colour);
            return m;
        }
        Material m = new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
        m.setBoolean("UseMaterialColors", true);
        m.setColor("Diffuse", colour);
        m.setColor("Ambient", colour);
        m.setColor("Specular", ColorRGBA.White.mult(0.2f));
        m.setFloat("Shininess", 8f);
        return m;
    }

    private static Geometry agar(AssetManager assets, Style style, long seed) {
        Quad q = new Quad(PLATE_UM, PLATE_UM);
        float reps = PLATE_UM / TILE_UM;
        q.scaleTextureCoordinates(new com.jme3.math.Vector2f(reps, reps));
        Geometry g = new Geometry("agar", q);
        g.setLocalTranslation(-PLATE_UM / 2, -PLATE_UM / 2, 0f);
        Texture2D tex = agarTexture(seed);
        if (style == Style.VIEWER) {
            // seen at a grazing angle from afar: mipmaps keep the grain from shimmering
            tex.setMinFilter(Texture.MinFilter.Trilinear);
        }
        Material m;
        if (style == Style.MICROSCOPE) {
            m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
            m.setTexture("ColorMap", tex);
        } else {
            m = new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
            m.setTexture("DiffuseMap", tex);
            m.setBoolean("UseMaterialColors", true);
            m.setColor("Diffuse", new ColorRGBA(0.42f, 0.46f, 0.38f, 1f));
            m.setColor("Ambient", new ColorRGBA(0.42f, 0.46f, 0.38f, 1f));
        }
        g.setMaterial(m);
        return g;
    }

    /**
     * Light agar with faint smooth blotches, fine grain and small specks (particles and pits of the
     * gel, {@value #SPECKS} per tile, 4–8 µm across, up to ±4 % of white), tileable: the specks give
     * phase correlation the texture a real plate has, so a drifting or tracked plate's motion can be
     * measured ({@code analyze --stage-motion}), and the thresholding something realistic to ignore.
     */
    private static Texture2D agarTexture(long seed) {
        int n = TEXTURE_PX;
        SplittableRandom rnd = new SplittableRandom(seed);
        float[] v = new float[n * n];
        // a few periodic low-frequency waves (tileable) plus per-texel grain
        int waves = 6;
        double[] kx = new double[waves];
        double[] ky = new double[waves];
        double[] ph = new double[waves];
        for (int w = 0; w < waves; w++) {
            kx[w] = 2 * Math.PI * (1 + rnd.nextInt(6)) / n;
            ky[w] = 2 * Math.PI * (1 + rnd.nextInt(6)) / n;
            ph[w] = rnd.nextDouble(2 * Math.PI);
        }
        for (int y = 0; y < n; y++) {
            for (int x = 0; x < n; x++) {
                double s = 0;
                for (int w = 0; w < waves; w++) {
                    s += Math.sin(kx[w] * x + ky[w] * y + ph[w]);
                }
                v[y * n + x] = (float) (0.80 + 0.012 * s + 0.02 * (rnd.nextDouble() - 0.5));
            }
        }
        for (int k = 0; k < SPECKS; k++) {
            double cx = rnd.nextDouble(n);
            double cy = rnd.nextDouble(n);
            double r = 0.5 + rnd.nextDouble();
            double amp = (rnd.nextBoolean() ? -0.04 : 0.025) * (0.5 + 0.5 * rnd.nextDouble());
            for (int dy = -3; dy <= 3; dy++) {
                for (int dx = -3; dx <= 3; dx++) {
                    int x = Math.floorMod((int) Math.floor(cx) + dx, n);
                    int y = Math.floorMod((int) Math.floor(cy) + dy, n);
                    double ex = Math.floor(cx) + dx - cx;
                    double ey = Math.floor(cy) + dy - cy;
                    v[y * n + x] += (float) (amp * Math.exp(-(ex * ex + ey * ey) / (2 * r * r)));
                }
            }
        }
        ByteBuffer buf = BufferUtils.createByteBuffer(n * n * 4);
        for (float f : v) {
            byte b = (byte) Math.max(0, Math.min(255, Math.round(f * 255)));
            buf.put(b).put(b).put(b).put((byte) 255);
        }
        buf.flip();
        Texture2D t = new Texture2D(new Image(Image.Format.RGBA8, n, n, buf, com.jme3.texture.image.ColorSpace.Linear));
        t.setWrap(Texture.WrapMode.Repeat);
        t.setMagFilter(Texture.MagFilter.Bilinear);
        t.setMinFilter(Texture.MinFilter.BilinearNoMipMaps);
        return t;
    }
}
