package org.ardusim.vehicle;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.ardusim.mavlink.MavCmd;
import org.junit.jupiter.api.Test;

/**
 * AUTO missions flown in lockstep as the fidelity scenarios fly them (GUIDED take-off to 12 m, AUTO from item 1,
 * ArduCopter's default parameters): where a speed change starts, how splines and LOITER_TURNS fly.
 */
class AutoMissionFlightTest {
    private static double maxSpeedWhile(MissionFlight f, int seq) {
        double m = 0;
        for (MissionFlight.Sample s : f.track) {
            if (s.seq() == seq && s.state().equals("AUTO/WP")) {
                m = Math.max(m, s.speedXY());
            }
        }
        return m;
    }

    @Test
    void aSpeedChangeAfterWaypointTwoCutsTheRunningLegShortAndSlowsTheNextAsArduCopter() throws Exception {
        // ArduCopter SITL 4.7 (fidelity/speed_change.csv): 8.7 and 9.0 m/s to waypoints 1 and 2, 7.0 m/s to
        // waypoint 3, 3.0 m/s to waypoint 4. The change runs when waypoint 2 is reached, half way through its corner,
        // when the leg to waypoint 3 is already accelerating: its acceleration can only be cut short; the leg after
        // it is planned at the new speed.
        try (MissionFlight f = new MissionFlight()) {
            f.waypoint(60, 0, 12).waypoint(60, 60, 12).changeSpeed(3).waypoint(0, 60, 12).waypoint(0, 0, 12).rtl()
                    .fly(12, 300);
            assertThat(maxSpeedWhile(f, 2)).as("leg to waypoint 2 at WPNAV_SPEED (its S-curve peaks at 9.2)")
                    .isGreaterThan(8.5);
            assertThat(maxSpeedWhile(f, 4)).as("leg to waypoint 3: acceleration cut short").isBetween(6.0, 8.0);
            double late = 0;
            double start = f.timeOfItem(5);
            for (MissionFlight.Sample s : f.track) {
                if (s.seq() == 5 && s.t() > start + 3) {
                    late = Math.max(late, s.speedXY());
                }
            }
            assertThat(late).as("leg to waypoint 4 at the new 3 m/s").isCloseTo(3, offset(0.15));
            assertThat(f.timeOfItem(6) - start).as("60 m at 3 m/s, about 21 s as on SITL").isBetween(20.0, 23.0);
        }
    }

    @Test
    void splineWaypointsAreFlownAsCurvesThroughEachPointWithoutStopping() throws Exception {
        try (MissionFlight f = new MissionFlight()) {
            f.item(MavCmd.NAV_SPLINE_WAYPOINT, 50, 0, 12, 0, 0).item(MavCmd.NAV_SPLINE_WAYPOINT, 80, 40, 15, 0, 0)
                    .item(MavCmd.NAV_SPLINE_WAYPOINT, 40, 80, 12, 0, 0).waypoint(0, 0, 12).rtl().fly(12, 300);
            double closest = Double.MAX_VALUE;
            double speedThere = 0;
            for (MissionFlight.Sample s : f.track) {
                double d = Math.hypot(s.x() - 80, s.y() - 40);
                if (d < closest) {
                    closest = d;
                    speedThere = s.speedXY();
                }
                assertThat(s.speedXY()).as("never above WPNAV_SPEED").isLessThan(10.05);
            }
            assertThat(closest).as("passes through the spline waypoint").isLessThan(1.5);
            assertThat(speedThere).as("without stopping there").isGreaterThan(2);
            double offChord = 0;
            for (MissionFlight.Sample s : f.track) {
                if (s.seq() == 2) {
                    // distance from the straight line (50,0)-(80,40)
                    double d = Math.abs(40 * (s.x() - 50) - 30 * s.y()) / 50;
                    offChord = Math.max(offChord, d);
                }
            }
            assertThat(offChord).as("the leg bends away from the straight chord").isGreaterThan(2);
            assertThat(f.v.armed()).as("mission flown to the RTL landing").isFalse();
        }
    }

    @Test
    void loiterTurnsFliesToTheCircleThenCirclesClockwiseForTheTurnsAtTheSpeedTheRadiusAllows() throws Exception {
        try (MissionFlight f = new MissionFlight()) {
            f.waypoint(20, 0, 12).item(MavCmd.NAV_LOITER_TURNS, 60, 0, 12, 2, 20).waypoint(0, 0, 12).rtl()
                    .fly(12, 300);
            double start = Double.NaN;
            double end = Double.NaN;
            double rMin = Double.MAX_VALUE;
            double rMax = 0;
            double swept = 0;
            double lastAngle = Double.NaN;
            for (MissionFlight.Sample s : f.track) {
                if (s.state().equals("AUTO/CIRCLE")) {
                    if (Double.isNaN(start)) {
                        start = s.t();
                    }
                    end = s.t();
                    double r = Math.hypot(s.x() - 60, s.y());
                    if (s.t() > start + 5) {
                        rMin = Math.min(rMin, r);
                        rMax = Math.max(rMax, r);
                    }
                    double a = Math.atan2(s.y(), s.x() - 60);
                    if (!Double.isNaN(lastAngle)) {
                        double d = a - lastAngle;
                        swept += Math.atan2(Math.sin(d), Math.cos(d));
                    }
                    lastAngle = a;
                }
            }
            assertThat(start).as("circling started from the edge leg").isGreaterThan(f.timeOfItem(2));
            assertThat(rMin).as("on the circle (the shaped target runs slightly inside)").isGreaterThan(17.5);
            assertThat(rMax).isLessThan(20.5);
            assertThat(swept / (2 * Math.PI)).as("two clockwise turns (north to east: the angle grows)")
                    .isCloseTo(2, offset(0.1));
            // speed sqrt(WPNAV_ACCEL·r/2) = 5 m/s → 0.25 rad/s; reached at 0.125 rad/s² (1 s lost); 2 turns ≈ 51.3 s
            assertThat(end - start).isCloseTo(4 * Math.PI / 0.25 + 1, offset(1.5));
        }
    }
}
