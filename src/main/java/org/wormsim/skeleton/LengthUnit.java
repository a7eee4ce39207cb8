package org.wormsim.skeleton;

/** Unit of skeleton coordinates. */
public enum LengthUnit {
    /** Micrometres. */
    UM("um"),
    /** Image pixels, when no pixel size is known. */
    PX("px");

    private final String token;

    LengthUnit(String token) {
        this.token = token;
    }

    public String token() {
        return token;
    }

    public static LengthUnit fromToken(String t) {
        for (LengthUnit u : values()) {
            if (u.token.equals(t)) {
                return u;
            }
        }
        throw new IllegalArgumentException("unknown length unit '" + t + "' (um or px)");
    }
}
