package lagrange.files;

/**
 * What is wrong with a file, and where: the field (such as {@code constraints[2].t}, or "" for
 * the whole file) and the reason. Checked, so that no caller can forget that files are bad.
 */
public final class ReadProblem extends Exception {

    private static final long serialVersionUID = 1L;

    private final String field;
    private final String reason;

    public ReadProblem(String field, String reason) {
        super(field.isEmpty() ? reason : field + " " + reason);
        this.field = field;
        this.reason = reason;
    }

    /** The field's path in the file, "" when the problem is the file as a whole. */
    public String field() {
        return field;
    }

    /** Why the field cannot be used. */
    public String reason() {
        return reason;
    }
}
