package org.ardusim.vehicle.dynamics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.junit.jupiter.api.Test;

/** The spline leg against ArduPilot's SplineCurve rules: end points and tangents, speed and acceleration limits. */
class SplineCurveTest {
    private static final double SPEED = 10;
    private static final double ACCEL = 2.5;

    /** Flies a spline from rest with a 100 Hz step; returns the target's last state, checking limits on the way. */
    private static Target fly(SplineCurve c, double maxS) {
        Target t = new Target();
        double dt = 0.01;
        double prevSpeed = 0;
        double prevVx = 0;
        double prevVy = 0;
        for (double time = 0; time < maxS && !c.reachedDestination(); time += dt) {
            c.advanceTargetAlongTrack(dt, t);
            double speed = Math.sqrt(t.vx * t.vx + t.vy * t.vy + t.vz * t.vz);
            assertThat(speed).as("speed limit").isLessThanOrEqualTo(SPEED + 1e-9);
            assertThat(Math.abs(speed - prevSpeed)).as("speed changes at half the acceleration limit")
                    .isLessThanOrEqualTo(0.5 * ACCEL * dt + 1e-9);
            if (speed > 1 && prevSpeed > 1) {
                // lateral acceleration from the turn of the velocity vector: at most half the limit (+ discretisation)
                double cross = (prevVx * t.vy - prevVy * t.vx) / (speed * prevSpeed);
                double lateral = Math.abs(Math.asin(Math.max(-1, Math.min(1, cross)))) / dt * speed;
                assertThat(lateral).as("lateral acceleration").isLessThan(0.5 * ACCEL * 1.1);
            }
            prevSpeed = speed;
            prevVx = t.vx;
            prevVy = t.vy;
        }
        return t;
    }

    @Test
    void aStoppingSplineEndsAtRestOnItsDestination() {
        SplineCurve c = new SplineCurve();
        c.setSpeedAccel(SPEED, 2.5, 1.5, ACCEL, 1);
        c.setOriginAndDestination(0, 0, 12, 50, 20, 12, 0, 0, 0, 0, 0, 0);
        assertThat(c.destinationSpeedMax()).isZero();
        Target t = fly(c, 120);
        assertThat(c.reachedDestination()).isTrue();
        // the target is placed before each step's advance: the last one is within one step of the destination
        assertThat(t.px).isCloseTo(50, offset(0.01));
        assertThat(t.py).isCloseTo(20, offset(0.01));
        // braked toward rest; the last metres go quicker in the curve's parameter (its tangent vanishes at a stop), so
        // the end is reached with a little speed left, which the position controller then takes out (as ArduPilot)
        assertThat(Math.hypot(t.vx, t.vy)).as("braked to almost rest").isLessThan(0.6);
    }

    @Test
    void aPassThroughSplineLeavesAlongTheGivenDirectionAtSpeed() {
        SplineCurve c = new SplineCurve();
        c.setSpeedAccel(SPEED, 2.5, 1.5, ACCEL, 1);
        // enter heading north, leave toward the east
        c.setOriginAndDestination(0, 0, 12, 50, 50, 12, 50, 0, 0, 0, 50, 0);
        assertThat(c.destinationSpeedMax()).as("a moving exit").isPositive();
        Target t = fly(c, 120);
        assertThat(t.px).isCloseTo(50, offset(0.1));
        assertThat(t.py).isCloseTo(50, offset(0.1));
        double speed = Math.hypot(t.vx, t.vy);
        assertThat(speed).isGreaterThan(1);
        assertThat(t.vx / speed).as("leaving east: no north component").isCloseTo(0, offset(0.05));
        assertThat(t.vy / speed).isCloseTo(1, offset(0.01));
    }

    @Test
    void tangentsLongerThanFourChordsAreScaledDownSoTheCurveDoesNotLoop() {
        SplineCurve c = new SplineCurve();
        c.setSpeedAccel(SPEED, 2.5, 1.5, ACCEL, 1);
        // 10 m chord, tangents of 100 m each: scaled to 40 m in all
        c.setOriginAndDestination(0, 0, 12, 10, 0, 12, 0, 100, 0, 0, -100, 0);
        Target t = new Target();
        double maxSide = 0;
        for (int i = 0; i < 100_000 && !c.reachedDestination(); i++) {
            c.advanceTargetAlongTrack(0.01, t);
            maxSide = Math.max(maxSide, Math.abs(t.py));
        }
        // scaled tangents (0, ±20): y(u) = 20u − 20u², 5 m at u = ½ (unscaled it would bulge 25 m)
        assertThat(maxSide).isCloseTo(5, offset(0.05));
        assertThat(t.px).isCloseTo(10, offset(0.1));
    }

    @Test
    void aZeroLengthSplineIsReachedAtOnce() {
        SplineCurve c = new SplineCurve();
        c.setSpeedAccel(SPEED, 2.5, 1.5, ACCEL, 1);
        c.setOriginAndDestination(5, 5, 5, 5, 5, 5, 1, 0, 0, 0, 1, 0);
        assertThat(c.reachedDestination()).isTrue();
    }
}
