package org.wormsim.track;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.jgrapht.alg.interfaces.MatchingAlgorithm;
import org.jgrapht.alg.matching.KuhnMunkresMinimalWeightBipartitePerfectMatching;
import org.jgrapht.graph.DefaultWeightedEdge;
import org.jgrapht.graph.SimpleWeightedGraph;

/**
 * A minimum-cost assignment of rows (tracks, or a touching group's members) to columns
 * (detections, or the slots of them), each row taking at most one column and each column at most
 * one row, a row left unassigned costing the gate. Solved by the Kuhn–Munkres algorithm (JGraphT's
 * {@link KuhnMunkresMinimalWeightBipartitePerfectMatching}) on the cost matrix padded to a square
 * with one dummy column per row (cost: the gate) and one dummy row per column (cost 0), so that the
 * matching is perfect; a pair costing the gate or more, or not a candidate (NaN), is never made.
 * The second-best assignment is found as in Murty's ranking of assignments: each row's decision in
 * the best one is forbidden in turn and the problem solved again.
 *
 * <p>Costs are rounded to multiples of 2<sup>−16</sup> before solving, so that the algorithm's
 * sums and differences are exact in floating point and its tests for zero do not fail by
 * rounding. Ties go to whatever the algorithm finds first scanning rows and columns in the order
 * given, so the same input always gives the same assignment.
 */
final class Assignment {
    private static final double QUANTUM = 1.0 / 65536;
    /** Never chosen: larger than any gate or sum of costs the tracker makes. */
    private static final double FORBIDDEN = 4096;

    private final int[] columnOfRow;
    private final double costTotal;

    private Assignment(int[] columnOfRow, double costTotal) {
        this.columnOfRow = columnOfRow;
        this.costTotal = costTotal;
    }

    /** The column given row {@code row}, or −1 when it stays unassigned. */
    int columnOf(int row) {
        return columnOfRow[row];
    }

    /** The assignment's cost: its pairs' costs plus the gate for each unassigned row. */
    double cost() {
        return costTotal;
    }

    /**
     * The least-cost assignment.
     *
     * @param cost rows × columns, NaN for a pair that is not a candidate
     * @param columns number of columns (rows may be none)
     * @param gate what leaving a row unassigned costs, &gt; 0
     */
    static Assignment best(double[][] cost, int columns, double gate) {
        double[] gates = new double[cost.length];
        Arrays.fill(gates, gate);
        Assignment a = solve(cost, columns, gates);
        if (a == null) {
            throw new IllegalStateException("leaving every row unassigned is always possible");
        }
        return a;
    }

    /**
     * The cost of the best assignment that differs from {@code best} in some row's decision, a
     * decision being the column's {@code decisionOfColumn} (slots of one detection are one decision)
     * or staying unassigned; +∞ when there is none.
     */
    static double secondBestCost(double[][] cost, int columns, double gate, int[] decisionOfColumn, Assignment best) {
        double second = Double.POSITIVE_INFINITY;
        for (int row = 0; row < cost.length; row++) {
            double[][] c = new double[cost.length][];
            for (int i = 0; i < cost.length; i++) {
                c[i] = cost[i].clone();
            }
            double[] gates = new double[cost.length];
            Arrays.fill(gates, gate);
            int taken = best.columnOf(row);
            if (taken < 0) {
                gates[row] = Double.NaN;
            } else {
                for (int j = 0; j < columns; j++) {
                    if (decisionOfColumn[j] == decisionOfColumn[taken]) {
                        c[row][j] = Double.NaN;
                    }
                }
            }
            Assignment other = solve(c, columns, gates);
            if (other != null) {
                second = Math.min(second, other.cost());
            }
        }
        return second;
    }

    /**
     * The least-cost assignment of the rows and columns not fixed, solved as one problem per
     * connected component of their candidate graph (an entry not NaN links a row and a column):
     * the column of each row, −1 when unassigned or fixed.
     */
    static int[] perComponent(double[][] cost, boolean[] fixedRow, boolean[] fixedColumn, double gate) {
        int u = fixedRow.length;
        int n = fixedColumn.length;
        int[] root = new int[u + n];
        for (int i = 0; i < root.length; i++) {
            root[i] = i;
        }
        for (int k = 0; k < u; k++) {
            for (int j = 0; j < n; j++) {
                if (!fixedRow[k] && !fixedColumn[j] && !Double.isNaN(cost[k][j])) {
                    root[find(root, k)] = find(root, u + j);
                }
            }
        }
        int[] columnOf = new int[u];
        Arrays.fill(columnOf, -1);
        boolean[] done = new boolean[u];
        for (int k0 = 0; k0 < u; k0++) {
            if (done[k0] || fixedRow[k0]) {
                continue;
            }
            List<Integer> rows = new ArrayList<>();
            List<Integer> cols = new ArrayList<>();
            for (int k = k0; k < u; k++) {
                if (!fixedRow[k] && find(root, k) == find(root, k0)) {
                    rows.add(k);
                    done[k] = true;
                }
            }
            for (int j = 0; j < n; j++) {
                if (!fixedColumn[j] && find(root, u + j) == find(root, k0)) {
                    cols.add(j);
                }
            }
            double[][] sub = new double[rows.size()][cols.size()];
            for (int r = 0; r < rows.size(); r++) {
                for (int c = 0; c < cols.size(); c++) {
                    sub[r][c] = cost[rows.get(r)][cols.get(c)];
                }
            }
            Assignment a = best(sub, cols.size(), gate);
            for (int r = 0; r < rows.size(); r++) {
                columnOf[rows.get(r)] = a.columnOf(r) < 0 ? -1 : cols.get(a.columnOf(r));
            }
        }
        return columnOf;
    }

    private static int find(int[] root, int i) {
        while (root[i] != i) {
            root[i] = root[root[i]];
            i = root[i];
        }
        return i;
    }

    /** Solves the padded problem; null when it can be met only by a forbidden pair. */
    private static Assignment solve(double[][] cost, int columns, double[] gates) {
        int rows = cost.length;
        int n = rows + columns;
        int[] columnOfRow = new int[rows];
        Arrays.fill(columnOfRow, -1);
        if (rows == 0) {
            return new Assignment(columnOfRow, 0);
        }
        SimpleWeightedGraph<Integer, DefaultWeightedEdge> g = new SimpleWeightedGraph<>(DefaultWeightedEdge.class);
        Set<Integer> left = new LinkedHashSet<>();
        Set<Integer> right = new LinkedHashSet<>();
        for (int i = 0; i < n; i++) {
            g.addVertex(i);
            left.add(i);
        }
        for (int j = 0; j < n; j++) {
            g.addVertex(n + j);
            right.add(n + j);
        }
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                g.setEdgeWeight(g.addEdge(i, n + j), entry(cost, gates, rows, columns, i, j));
            }
        }
        MatchingAlgorithm.Matching<Integer, DefaultWeightedEdge> m =
                new KuhnMunkresMinimalWeightBipartitePerfectMatching<>(g, left, right).getMatching();
        for (DefaultWeightedEdge e : m.getEdges()) {
            if (g.getEdgeWeight(e) >= FORBIDDEN) {
                return null;
            }
            int a = g.getEdgeSource(e);
            int b = g.getEdgeTarget(e);
            int row = Math.min(a, b);
            int col = Math.max(a, b) - n;
            if (row < rows && col < columns) {
                columnOfRow[row] = col;
            }
        }
        double total = 0;
        for (int i = 0; i < rows; i++) {
            total += columnOfRow[i] < 0 ? quantized(gates[i]) : quantized(cost[i][columnOfRow[i]]);
        }
        return new Assignment(columnOfRow, total);
    }

    /** Entry (i, j) of the padded square: real rows then one dummy row per column; real columns then one dummy column per row. */
    private static double entry(double[][] cost, double[] gates, int rows, int columns, int i, int j) {
        boolean realRow = i < rows;
        boolean realColumn = j < columns;
        if (realRow && realColumn) {
            double c = cost[i][j];
            return Double.isNaN(c) || c >= gates[i] ? FORBIDDEN : quantized(c);
        }
        if (realRow) {
            return j - columns == i && !Double.isNaN(gates[i]) ? quantized(gates[i]) : FORBIDDEN;
        }
        if (realColumn) {
            return i - rows == j ? 0 : FORBIDDEN;
        }
        return 0;
    }

    private static double quantized(double c) {
        if (!(c >= 0) || c >= FORBIDDEN / 8) {
            throw new IllegalArgumentException("cost must be in [0, " + FORBIDDEN / 8 + "), got " + c);
        }
        return Math.rint(c / QUANTUM) * QUANTUM;
    }
}
