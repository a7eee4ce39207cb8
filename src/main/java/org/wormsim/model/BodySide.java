package org.wormsim.model;

/** The side of the body a bend goes toward: ventral (positive D/V bend) or dorsal. */
public enum BodySide {
    VENTRAL(1),
    DORSAL(-1);

    private final int sign;

    BodySide(int sign) {
        this.sign = sign;
    }

    /** +1 ventral, −1 dorsal: the sign of the CPG activation that drives this side. */
    public int sign() {
        return sign;
    }
}
