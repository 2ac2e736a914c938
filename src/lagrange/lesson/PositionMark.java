package lagrange.lesson;

import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import lagrange.Neville;

/**
 * The mark {@code {position at T}} in a page's reveal: where the animated particle is at time T,
 * computed from the page's own keyframes by Neville's algorithm on x and on y, with the Lagrange
 * weights that give it, so that practice problem 2's answer is the program's, not typed in:
 * "weights (3, 6, -1)/8 on A, B, C: P(0.5) = (200, 217.5)". Keyframes are named A, B, C, ... as
 * the lecture names them; the position is in stage units, y down, as the window draws it.
 */
public final class PositionMark {

    /** {position at 0.5}, {position at 1.25}, {position at -1}: the time is a plain decimal. */
    static final Pattern MARK = Pattern.compile("\\{position at (-?[0-9]+(?:\\.[0-9]+)?)\\}");
    /** Decimals the position is written with: a hundredth of a pixel is below what the eye sees. */
    private static final int DECIMALS = 2;

    private PositionMark() {
    }

    /** {@code reveal} with every position mark put in, computed from the keyframes in {@code page}, a file's plain tree. */
    public static String fill(String reveal, Object page) {
        // copied by hand: the browser's class library (TeaVM) has no Matcher.appendReplacement on a StringBuilder
        Matcher marks = MARK.matcher(reveal);
        StringBuilder filled = new StringBuilder();
        int copied = 0;
        while (marks.find()) {
            filled.append(reveal, copied, marks.start()).append(at(marks.group(1), page));
            copied = marks.end();
        }
        return filled.append(reveal, copied, reveal.length()).toString();
    }

    /** The weights and the position at {@code time}, written as the mark wrote it, or why there is none. */
    static String at(String time, Object page) {
        double t = Double.parseDouble(time);
        double[][] keyframes = keyframes(page);
        if (keyframes == null) {
            return "(the position needs two or more keyframes, each with a time, x and y)";
        }
        double[] times = keyframes[0];
        StringBuilder names = new StringBuilder();
        for (int i = 0; i < times.length; i++) {
            names.append(i == 0 ? "" : ", ").append(name(i));
        }
        try {
            return "weights " + CommonDenominator.of(Neville.weights(times, t)) + " on " + names + ": P("
                    + time + ") = (" + decimal(Neville.iterative(times, keyframes[1], t)) + ", "
                    + decimal(Neville.iterative(times, keyframes[2], t)) + ")";
        } catch (IllegalArgumentException none) { // two keyframes at one time, or a position beyond doubles
            return "(no position: " + none.getMessage() + ")";
        }
    }

    /** The keyframes' times, xs and ys, or null when the page has fewer than two keyframes that give all three. */
    private static double[][] keyframes(Object page) {
        if (!(page instanceof Map<?, ?> file) || !(file.get("keyframes") instanceof List<?> list) || list.size() < 2) {
            return null;
        }
        double[][] columns = new double[3][list.size()];
        String[] fields = {"time", "x", "y"};
        for (int i = 0; i < list.size(); i++) {
            if (!(list.get(i) instanceof Map<?, ?> keyframe)) {
                return null;
            }
            for (int f = 0; f < fields.length; f++) {
                if (!(keyframe.get(fields[f]) instanceof Number number)) {
                    return null;
                }
                columns[f][i] = number.doubleValue();
            }
        }
        return columns;
    }

    /** A, B, ..., Z, then K26, K27, ...: more keyframes than letters still get names. */
    private static String name(int i) {
        return i < 26 ? String.valueOf((char) ('A' + i)) : "K" + i;
    }

    /** 217.5, 200, 216.67: at most two decimals, no trailing zeros. */
    private static String decimal(double v) {
        return BigDecimal.valueOf(v).setScale(DECIMALS, RoundingMode.HALF_EVEN).stripTrailingZeros().toPlainString();
    }
}
