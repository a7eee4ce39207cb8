package org.wormsim.render;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;

/**
 * A jME {@link BaseAppState} whose lifecycle hooks ({@code initialize}, {@code cleanup},
 * {@code onEnable}, {@code onDisable}) do nothing, for the app states that act only in their
 * per-frame hooks ({@code update}, {@code postRender}) or override just the hooks they use.
 */
abstract class BareAppState extends BaseAppState {
    @Override
    protected void initialize(Application app) {
    }

    @Override
    protected void cleanup(Application app) {
    }

    @Override
    protected void onEnable() {
    }

    @Override
    protected void onDisable() {
    }
}
