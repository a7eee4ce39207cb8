package org.wormsim.render;

import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * Quiets jME's java.util.logging output for as long as this object is held: INFO chatter off,
 * and the asset manager's warnings about optional loaders (Ogre, glTF, OGG…) that this program
 * never uses, and the window's own report of a failed context (the owner reports it). java.util.logging keeps loggers weakly, so the owner keeps this reference.
 */
final class JmeLogging {
    private final Logger jme = Logger.getLogger("com.jme3");
    private final Logger assets = Logger.getLogger("com.jme3.asset.AssetConfig");
    private final Logger window = Logger.getLogger("com.jme3.system.lwjgl.LwjglWindow");

    JmeLogging() {
        jme.setLevel(Level.WARNING);
        assets.setLevel(Level.SEVERE);
        // context failures reach the owner through handleError and are reported there, in one line
        window.setLevel(Level.OFF);
    }
}
