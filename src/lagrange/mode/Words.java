package lagrange.mode;

/** Wording the modes share, so that every count reads right: "1 keyframe", "2 keyframes". */
public final class Words {

    private Words() {
    }

    /** The count and the noun, plural unless the count is 1: count(1, "point") is "1 point". */
    public static String count(int count, String noun) {
        return count + " " + (count == 1 ? noun : noun + "s");
    }
}
