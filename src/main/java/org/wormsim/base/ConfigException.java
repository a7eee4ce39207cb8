package org.wormsim.base;

/** A configuration value that is missing, malformed or out of range; the message names the field. */
public final class ConfigException extends UserException {
    private static final long serialVersionUID = 1L;
    private final String field;

    public ConfigException(String field, String problem) {
        super(field + ": " + problem);
        this.field = field;
    }

    /** Dotted path of the offending field, e.g. {@code cpg.intervalMs}. */
    public String field() {
        return field;
    }

    /** Same problem, with the field path prefixed by {@code parent}. */
    public ConfigException within(String parent) {
        return new ConfigException(parent + "." + field, getMessage().substring(field.length() + 2));
    }
}
