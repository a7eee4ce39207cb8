package org.wormsim.render;

import com.jme3.asset.AssetManager;
import com.jme3.light.AmbientLight;
import com.jme3.light.DirectionalLight;
import com.jme3.material.Material;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.shape.Quad;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.wormsim.microscope.Appearance;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * The world a camera looks at: one or more worms ({@link WormModel}: one box per segment, length
 * l_i, cross-section 2r_i, as in the model) lying on a textured agar plane z = 0. Seen through the
 * microscope, a vertical disc at each joint fills the wedge the two boxes leave on the outside of a
 * bend, so the silhouette is a smooth body, as a real worm's is. Scene units are µm, z up. The
 * scene only mirrors {@link BodyState} snapshots; it never advances anything itself. It holds as
 * many worms as the most states it has mirrored at once: a worm is made the first time it is
 * needed and reused after; worms beyond the states of a frame are hidden. All worms share the one
 * body, its materials, and so a single draw of the scene.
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
    private final Body body;
    private final boolean micro;
    private final Appearance look;
    private final WormModel.Materials materials;
    private final List<WormModel> worms = new ArrayList<>();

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
        this.body = body;
        this.micro = style == Style.MICROSCOPE;
        this.look = look;
        float body0 = (float) Appearance.WORM_GREY;
        Material wormMat = material(assets, style, micro
                ? new ColorRGBA(body0, body0, body0, 1f) : new ColorRGBA(0.85f, 0.62f, 0.45f, 1f));
        Material headMat = micro ? wormMat : material(assets, style, new ColorRGBA(0.95f, 0.35f, 0.25f, 1f));
        materials = new WormModel.Materials(wormMat, headMat, material(assets, style, grey(look.coreGrey())),
                material(assets, style, grey(look.haloGrey())));
        WormModel first = new WormModel("worm", body, micro, look, materials);
        worms.add(first);
        root.attachChild(first.node());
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

    /** Worms the scene holds (shown or hidden). */
    int wormCount() {
        return worms.size();
    }

    /** Moves the (first) worm to its pose in {@code s}, hiding any others. */
    void mirror(BodyState s) {
        mirror(List.of(s));
    }

    /** Moves worm k to its pose in {@code states.get(k)}, making worms as needed and hiding those beyond the states. */
    void mirror(List<BodyState> states) {
        if (states.isEmpty()) {
            throw new IllegalArgumentException("need at least one body state");
        }
        while (worms.size() < states.size()) {
            WormModel w = new WormModel("worm" + (worms.size() + 1), body, micro, look, materials);
            worms.add(w);
            root.attachChild(w.node());
        }
        for (int k = 0; k < worms.size(); k++) {
            WormModel w = worms.get(k);
            if (k < states.size()) {
                w.mirror(states.get(k));
                w.node().setCullHint(Spatial.CullHint.Inherit);
            } else {
                w.node().setCullHint(Spatial.CullHint.Always);
            }
        }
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
