package lagrange;

import static org.junit.jupiter.api.Assertions.assertThrows;

import lagrange.Subdivision.Parametrization;

/** Polylines and helpers shared by the Subdivision and JSpline tests. */
final class SubdivisionFixtures {

    private SubdivisionFixtures() {
    }

    /** Every public way to refine, so that one test covers them all. */
    enum Scheme {
        LECTURE, UNIFORM, CHORDAL, CENTRIPETAL, J_0, J_HALF, J_1, J_ONE_AND_A_HALF;

        double[][] refine(double[][] points, int levels) {
            switch (this) {
                case LECTURE: return Subdivision.refine(points, levels);
                case UNIFORM: return Subdivision.refine(points, levels, Parametrization.UNIFORM);
                case CHORDAL: return Subdivision.refine(points, levels, Parametrization.CHORDAL);
                case CENTRIPETAL:
                    return Subdivision.refine(points, levels, Parametrization.CENTRIPETAL);
                case J_0: return Subdivision.jSpline(points, levels, 0);
                case J_HALF: return Subdivision.jSpline(points, levels, 1.0 / 2);
                case J_1: return Subdivision.jSpline(points, levels, 1);
                default: return Subdivision.jSpline(points, levels, 3.0 / 2);
            }
        }

        /** Whether the scheme keeps every input point, not only the two ends. */
        boolean interpolates() {
            return ordinal() <= CENTRIPETAL.ordinal();
        }
    }

    /** m distinct points of a wavy, unevenly spaced polyline. */
    static double[][] wiggle(int m) {
        double[][] points = new double[m][];
        for (int k = 0; k < m; k++) {
            points[k] = new double[] {k * 1.7 + Math.sin(k), 3 * Math.cos(1.3 * k)};
        }
        return points;
    }

    /** "x y; x y; ..." as points, of any one dimension. */
    static double[][] parse(String points) {
        String[] rows = points.split(";");
        double[][] parsed = new double[rows.length][];
        for (int i = 0; i < rows.length; i++) {
            String[] coordinates = rows[i].trim().split(" +");
            parsed[i] = new double[coordinates.length];
            for (int d = 0; d < coordinates.length; d++) {
                parsed[i][d] = Double.parseDouble(coordinates[d]);
            }
        }
        return parsed;
    }

    /** The point rotated by the angle whose cosine and sine times a scale are given, shifted. */
    static double[] move(double[] p, double cos, double sin, double tx, double ty) {
        return new double[] {cos * p[0] - sin * p[1] + tx, sin * p[0] + cos * p[1] + ty};
    }

    /** The message of the IllegalArgumentException that the call must throw. */
    static String refused(org.junit.jupiter.api.function.Executable call) {
        return assertThrows(IllegalArgumentException.class, call).getMessage();
    }

    /** The point sum of weights[k] times points[first + k], in the order refine sums it. */
    static double[] combine(double[] weights, double[][] points, int first) {
        double[] point = new double[points[0].length];
        for (int k = 0; k < weights.length; k++) {
            for (int d = 0; d < point.length; d++) {
                point[d] += weights[k] * points[first + k][d];
            }
        }
        return point;
    }
}
