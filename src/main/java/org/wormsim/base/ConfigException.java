package org.wormsim.base;

/** A configuration value that is missing, malformed or out of range; the message names the field. */
public final class ConfigException extends UserException {
    private static final long serialVersionUID = 1L;
    private final String field;
    private final String problem;

    public ConfigException(String field, String problem) {
        super(field + ": " + problem);
        this.field = field;
        this.problem = problem;
    }

    private ConfigException(String source, String field, String problem, ConfigException cause) {
        super(source + ": " + field + ": " + problem, cause);
        this.field = field;
        this.problem = problem;
    }

    /** The same problem, said to come from {@code source} (the settings file that holds the value). */
    public ConfigException in(Object source) {
        return new ConfigException(String.valueOf(source), field, problem, this);
    }

    /** Dotted path of the offending field, e.g. {@code cpg.intervalMs}, or the option that set it. */
    public String field() {
        return field;
    }

    /** What is wrong with the value, e.g. {@code must be > 0, got -1.0}. */
    public String problem() {
        return problem;
    }

    /** Same problem, with the field path prefixed by {@code parent}. */
    public ConfigException within(String parent) {
        return new ConfigException(parent + "." + field, problem);
    }
}
