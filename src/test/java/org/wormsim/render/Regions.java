package org.wormsim.render;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.wormsim.base.GrayImage;

/** Connected dark regions of a frame, for checking renders without the analyzer. */
public final class Regions {
    private Regions() {
    }

    /** A labelled region: its pixels' extents along and across its principal axis. */
    public record Region(int area, double lengthPx, double widthPx, double cx, double cy, int minX, int minY, int maxX,
            int maxY) {
    }

    public static Region largestDark(GrayImage f, int threshold) {
        return dark(f, threshold).stream().max(Comparator.comparingInt(Region::area)).orElseThrow();
    }

    static int countDark(GrayImage f, int threshold, int minArea) {
        return (int) dark(f, threshold).stream().filter(r -> r.area() >= minArea).count();
    }

    static double meanOutside(GrayImage f, int threshold) {
        double s = 0;
        int n = 0;
        for (int y = 0; y < f.height(); y++) {
            for (int x = 0; x < f.width(); x++) {
                if (f.get(x, y) >= threshold) {
                    s += f.get(x, y);
                    n++;
                }
            }
        }
        return s / n;
    }

    /** 8-connected regions of pixels darker than {@code threshold}. */
    static List<Region> dark(GrayImage f, int threshold) {
        int w = f.width();
        int h = f.height();
        boolean[] seen = new boolean[w * h];
        List<Region> out = new ArrayList<>();
        for (int i = 0; i < w * h; i++) {
            if (seen[i] || f.get(i % w, i / w) >= threshold) {
                continue;
            }
            List<int[]> px = new ArrayList<>();
            ArrayDeque<Integer> q = new ArrayDeque<>();
            q.add(i);
            seen[i] = true;
            while (!q.isEmpty()) {
                int p = q.poll();
                int x = p % w;
                int y = p / w;
                px.add(new int[] {x, y});
                for (int dy = -1; dy <= 1; dy++) {
                    for (int dx = -1; dx <= 1; dx++) {
                        int nx = x + dx;
                        int ny = y + dy;
                        if (nx >= 0 && ny >= 0 && nx < w && ny < h && !seen[ny * w + nx] && f.get(nx, ny) < threshold) {
                            seen[ny * w + nx] = true;
                            q.add(ny * w + nx);
                        }
                    }
                }
            }
            out.add(measure(px));
        }
        return out;
    }

    private static Region measure(List<int[]> px) {
        double mx = 0;
        double my = 0;
        int x0 = Integer.MAX_VALUE;
        int y0 = Integer.MAX_VALUE;
        int x1 = Integer.MIN_VALUE;
        int y1 = Integer.MIN_VALUE;
        for (int[] p : px) {
            mx += p[0];
            my += p[1];
            x0 = Math.min(x0, p[0]);
            y0 = Math.min(y0, p[1]);
            x1 = Math.max(x1, p[0]);
            y1 = Math.max(y1, p[1]);
        }
        mx /= px.size();
        my /= px.size();
        double sxx = 0;
        double syy = 0;
        double sxy = 0;
        for (int[] p : px) {
            double dx = p[0] - mx;
            double dy = p[1] - my;
            sxx += dx * dx;
            syy += dy * dy;
            sxy += dx * dy;
        }
        double a = 0.5 * Math.atan2(2 * sxy, sxx - syy);
        double ux = Math.cos(a);
        double uy = Math.sin(a);
        double lo = Double.MAX_VALUE;
        double hi = -Double.MAX_VALUE;
        double lo2 = Double.MAX_VALUE;
        double hi2 = -Double.MAX_VALUE;
        for (int[] p : px) {
            double along = (p[0] - mx) * ux + (p[1] - my) * uy;
            double across = -(p[0] - mx) * uy + (p[1] - my) * ux;
            lo = Math.min(lo, along);
            hi = Math.max(hi, along);
            lo2 = Math.min(lo2, across);
            hi2 = Math.max(hi2, across);
        }
        return new Region(px.size(), hi - lo + 1, hi2 - lo2 + 1, mx, my, x0, y0, x1, y1);
    }
}
