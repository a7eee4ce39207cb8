package org.wormsim.render;

import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * Quiets jME's java.util.logging output for as long as this object is held: INFO chatter off,
 * and the asset manager's warnings about optional loaders (Ogre, glTF, OGG…) that this program
 * never uses. java.util.logging keeps loggers weakly, so the owner keeps this reference.
 */
final class JmeLogging {
    private final Logger jme = Logger.getLogger("com.jme3");
    private final Logger assets = Logger.getLogger("com.jme3.asset.AssetConfig");

    JmeLogging() {
        jme.setLevel(Level.WARNING);
        assets.setLevel(Level.SEVERE);
    }
}
