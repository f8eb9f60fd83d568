package org.ardusim.protocol.mbcap;

import java.util.ArrayList;
import java.util.List;

/** Predicted positions and the risk test between two beacons. Pure functions on local metres. */
final class Prediction {
    private Prediction() {
    }

    /** A local position: metres east and north of the experiment origin, altitude above home. */
    record Point(double eastM, double northM, double altM) {
        double horizontalM(Point o) {
            return Math.hypot(eastM - o.eastM, northM - o.northM);
        }
    }

    /**
     * Positions every {@code hopS} from {@code from}, flying at {@code speedMps} through {@code route} (the rest of
     * the mission, in order), {@code count} points at most; stops at the last route point.
     */
    static List<Point> alongRoute(Point from, List<Point> route, double speedMps, double hopS, int count) {
        List<Point> out = new ArrayList<>(count);
        out.add(from);
        double step = speedMps * hopS;
        Point at = from;
        int next = 0;
        while (out.size() < count && next < route.size()) {
            double left = step;
            while (next < route.size()) {
                Point target = route.get(next);
                double d = Math.hypot(Math.hypot(target.eastM() - at.eastM(), target.northM() - at.northM()),
                        target.altM() - at.altM());
                if (d <= left) {
                    left -= d;
                    at = target;
                    next++;
                } else {
                    double f = left / d;
                    at = new Point(at.eastM() + f * (target.eastM() - at.eastM()),
                            at.northM() + f * (target.northM() - at.northM()), at.altM() + f * (target.altM() - at.altM()));
                    left = 0;
                    break;
                }
            }
            out.add(at);
        }
        return out;
    }

    /**
     * Whether the two beacons predict a collision risk: a pair of points closer than {@code distanceM}
     * horizontally and {@code altitudeM} vertically at times at most {@code windowNanos} apart. A beacon with one
     * point (a UAV hovering) holds at every time.
     */
    static boolean risk(Beacon a, Beacon b, double distanceM, double altitudeM, long windowNanos) {
        boolean aStatic = a.isStatic();
        boolean bStatic = b.isStatic();
        int na = aStatic ? 1 : a.count();
        int nb = bStatic ? 1 : b.count();
        for (int i = 0; i < na; i++) {
            long ti = a.timeNanos() + (long) i * a.hopMs() * 1_000_000L;
            for (int j = 0; j < nb; j++) {
                long tj = b.timeNanos() + (long) j * b.hopMs() * 1_000_000L;
                if (!aStatic && !bStatic && Math.abs(ti - tj) > windowNanos) {
                    continue;
                }
                if (Math.hypot(a.east(i) - b.east(j), a.north(i) - b.north(j)) < distanceM
                        && Math.abs(a.alt(i) - b.alt(j)) < altitudeM) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The smallest horizontal distance between two polylines of local points. */
    static double polylineDistanceM(List<Point> a, List<Point> b) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i < a.size(); i++) {
            for (int j = 0; j < b.size(); j++) {
                Point a0 = a.get(i);
                Point a1 = a.get(Math.min(i + 1, a.size() - 1));
                Point b0 = b.get(j);
                Point b1 = b.get(Math.min(j + 1, b.size() - 1));
                best = Math.min(best, org.ardusim.protocol.formation.SafeTakeOff.segmentDistanceM(
                        new org.ardusim.protocol.formation.SafeTakeOff.Point(a0.eastM(), a0.northM()),
                        new org.ardusim.protocol.formation.SafeTakeOff.Point(a1.eastM(), a1.northM()),
                        new org.ardusim.protocol.formation.SafeTakeOff.Point(b0.eastM(), b0.northM()),
                        new org.ardusim.protocol.formation.SafeTakeOff.Point(b1.eastM(), b1.northM())));
            }
        }
        return best;
    }

    /** A beacon's points as a list. */
    static List<Point> points(Beacon b) {
        List<Point> out = new ArrayList<>(b.count());
        for (int i = 0; i < b.count(); i++) {
            out.add(new Point(b.east(i), b.north(i), b.alt(i)));
        }
        return out;
    }

    /** Distance from {@code p} to the polyline of a beacon's points (the point itself for one point). */
    static double distanceToPathM(Point p, Beacon b) {
        double best = Math.hypot(p.eastM() - b.east(0), p.northM() - b.north(0));
        for (int i = 1; i < b.count(); i++) {
            best = Math.min(best, segment(p, b.east(i - 1), b.north(i - 1), b.east(i), b.north(i))[0]);
        }
        return best;
    }

    /** {distance, closest east, closest north} from p to segment (ax, ay)-(bx, by). */
    static double[] segment(Point p, double ax, double ay, double bx, double by) {
        double dx = bx - ax;
        double dy = by - ay;
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : ((p.eastM() - ax) * dx + (p.northM() - ay) * dy) / len2;
        t = Math.max(0, Math.min(1, t));
        double cx = ax + t * dx;
        double cy = ay + t * dy;
        return new double[] {Math.hypot(p.eastM() - cx, p.northM() - cy), cx, cy};
    }

    /** The closest point of a beacon's path to {@code p}: {east, north}. */
    static double[] closestOnPath(Point p, Beacon b) {
        double[] best = {Math.hypot(p.eastM() - b.east(0), p.northM() - b.north(0)), b.east(0), b.north(0)};
        for (int i = 1; i < b.count(); i++) {
            double[] s = segment(p, b.east(i - 1), b.north(i - 1), b.east(i), b.north(i));
            if (s[0] < best[0]) {
                best = s;
            }
        }
        return new double[] {best[1], best[2]};
    }
}
