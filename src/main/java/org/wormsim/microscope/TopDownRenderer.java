package org.wormsim.microscope;

import java.util.List;
import org.wormsim.base.GrayImage;
import org.wormsim.model.Body;
import org.wormsim.model.BodyState;

/**
 * Draws the microscope scene of one worm, or of several sharing one body, dark bodies on light
 * agar, seen straight down through a {@link TopDownView}, into a grey image: the raw frame, before
 * {@link MicroscopeOptics}. Owns whatever context it draws with (a GL context, say): close it.
 */
public interface TopDownRenderer extends AutoCloseable {
    /** Renders {@code state} seen through {@code view}, whose size must be the renderer's. */
    default GrayImage render(BodyState state, TopDownView view) {
        return render(List.of(state), view);
    }

    /**
     * Renders every worm of {@code states} (at least one; where they overlap, one silhouette)
     * seen through {@code view}, whose size must be the renderer's.
     */
    GrayImage render(List<BodyState> states, TopDownView view);

    /** Releases the renderer's context; idempotent. */
    @Override
    void close();

    /** Opens a renderer of worms of one body at a fixed image size. */
    @FunctionalInterface
    interface Factory {
        /**
         * @param width image width, px
         * @param height image height, px
         * @param seed seeds the agar texture
         * @param appearance body core and halo
         */
        TopDownRenderer open(Body body, int width, int height, long seed, Appearance appearance);
    }
}
