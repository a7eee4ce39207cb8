package org.wormsim.model;

import java.util.List;
import org.wormsim.base.Bounds;
import org.wormsim.base.ConfigException;

/** Validation helpers shared by the parameter records; each failure names its field. */
final class Check {
    private Check() {
    }

    static double positive(String field, double v) {
        finite(field, v);
        if (v <= 0) {
            throw new ConfigException(field, "must be > 0, got " + v);
        }
        return v;
    }

    static double finite(String field, double v) {
        if (!Double.isFinite(v)) {
            throw new ConfigException(field, "must be a finite number, got " + v);
        }
        return v;
    }

    /** {@code v} in [lo, hi]; the message gives the range and {@code why} it holds (docs/MODEL.md §8). */
    static double range(String field, double v, double lo, double hi, String why) {
        return Bounds.check(field, v, lo, hi, why);
    }

    static <T> List<T> present(String field, List<T> list) {
        if (list == null) {
            throw new ConfigException(field, "is missing");
        }
        for (int i = 0; i < list.size(); i++) {
            if (list.get(i) == null) {
                throw new ConfigException(field + "[" + i + "]", "is missing");
            }
        }
        return List.copyOf(list);
    }

    static <T> T present(String field, T value) {
        if (value == null) {
            throw new ConfigException(field, "is missing");
        }
        return value;
    }
}
