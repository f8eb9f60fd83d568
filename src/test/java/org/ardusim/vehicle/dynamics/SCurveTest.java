package org.ardusim.vehicle.dynamics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.junit.jupiter.api.Test;

/**
 * The S-curve against what ArduPilot's SCurve guarantees: limits respected, position to jerk continuous, rest to
 * rest, and the segment times of known cases worked out by hand (ArduCopter's defaults: WPNAV_SPEED 10 m/s,
 * WPNAV_ACCEL 2.5 m/s², WPNAV_JERK 1 m/s³, snap chosen so that the jerk pulse lasts tj = 0.3 s).
 */
class SCurveTest {
    /** Snap that gives a 0.3 s raised-cosine pulse at jerk 1: tj = J·π/(2·S). */
    private static final double SNAP = Math.PI / 0.6;
    private static final double JERK = 1;
    private static final double ACCEL = 2.5;
    private static final double SPEED = 10;

    private static SCurve northLeg(double length) {
        SCurve c = new SCurve();
        c.planTrack(0, 0, 10, length, 0, 10, SPEED, 2.5, 1.5, ACCEL, 1, SNAP, JERK);
        return c;
    }

    @Test
    void longLegTakesTheTimeWorkedOutByHand() {
        // acceleration: jerk hold t2 = A/J − tj = 2.2 s, acceleration hold t4 = V/A − tj − A/J = 1.2 s,
        // so 4·0.3 + 2·2.2 + 1.2 = 6.8 s over 10/2·6.8 = 34 m; the same to stop; cruise (150 − 68)/10 = 8.2 s
        SCurve c = northLeg(150);
        assertThat(c.timeAccelEnd()).isCloseTo(6.8, offset(1e-9));
        assertThat(c.timeDecelStart()).isCloseTo(15.0, offset(1e-9));
        assertThat(c.timeEnd()).isCloseTo(21.8, offset(1e-9));
        c.evaluate(6.8);
        assertThat(c.v()).isCloseTo(10, offset(1e-9));
        assertThat(c.s()).isCloseTo(34, offset(1e-9));
    }

    @Test
    void sixtyMetreLegPeaksBelowTheSpeedLimitInItsMiddle() {
        // half the leg (30 m) limits the acceleration hold: the root of 1.25·t² + 4.2·t + 7·2.8 = 30 is 0.8951 s,
        // peak 2.5·(0.6 + 2.2 + 0.8951) = 9.238 m/s, no cruise, 2·6.4951 s in all
        SCurve c = northLeg(60);
        double t4 = -4.2 + Math.sqrt(1.96 + 24);
        assertThat(c.timeEnd()).isCloseTo(2 * (1.2 + 4.4 + t4), offset(1e-9));
        c.evaluate(c.timeEnd() / 2);
        assertThat(c.v()).isCloseTo(2.5 * (0.6 + 2.2 + t4), offset(1e-9));
        assertThat(c.s()).isCloseTo(30, offset(1e-9));
    }

    @Test
    void shortLegLowersItsAccelerationToFitWithoutHolding() {
        // 1 m per half: the jerk pulses meet (no acceleration hold) with A = J·(a − tj), a³ − 0.3·a² = 1
        SCurve c = northLeg(2);
        double lo = 0.3;
        double hi = 3;
        for (int i = 0; i < 100; i++) {
            double m = (lo + hi) / 2;
            if (m * m * (m - 0.3) < 1) {
                lo = m;
            } else {
                hi = m;
            }
        }
        assertThat(c.timeEnd()).isCloseTo(4 * lo, offset(1e-9));
        c.evaluate(2 * lo);
        assertThat(c.v()).isCloseTo((lo - 0.3) * lo, offset(1e-9));
        assertThat(c.s()).isCloseTo(1, offset(1e-9));
    }

    @Test
    void everyLegRespectsSpeedAccelerationJerkAndSnapAndIsContinuous() {
        for (double len : new double[] {0.02, 0.5, 2, 7, 19.6, 60, 150, 1000}) {
            SCurve c = northLeg(len);
            double dt = 1e-4;
            double prevS = 0;
            double prevV = 0;
            double prevA = 0;
            double prevJ = 0;
            for (double t = 0; t <= c.timeEnd() + dt; t += dt) {
                c.evaluate(t);
                assertThat(c.v()).as("speed at %.4f s of %s m", t, len).isBetween(-1e-9, SPEED + 1e-9);
                assertThat(Math.abs(c.a())).as("acceleration").isLessThanOrEqualTo(ACCEL + 1e-9);
                assertThat(Math.abs(c.jerk())).as("jerk").isLessThanOrEqualTo(JERK + 1e-9);
                if (t > 0) {
                    assertThat(c.s()).as("distance never goes back").isGreaterThanOrEqualTo(prevS - 1e-12);
                    assertThat(Math.abs(c.s() - prevS)).as("position continuous").isLessThan(SPEED * dt + 1e-9);
                    assertThat(Math.abs(c.v() - prevV)).as("velocity continuous").isLessThan(ACCEL * dt + 1e-9);
                    assertThat(Math.abs(c.a() - prevA)).as("acceleration continuous").isLessThan(JERK * dt + 1e-9);
                    assertThat(Math.abs(c.jerk() - prevJ)).as("jerk continuous, snap-limited")
                            .isLessThan(SNAP * dt * 1.001 + 1e-9);
                }
                prevS = c.s();
                prevV = c.v();
                prevA = c.a();
                prevJ = c.jerk();
            }
            c.evaluate(c.timeEnd());
            assertThat(c.s()).as("ends at the destination").isCloseTo(len, offset(1e-9 * Math.max(1, len)));
            assertThat(c.v()).as("ends at rest").isCloseTo(0, offset(1e-9));
            assertThat(c.a()).isCloseTo(0, offset(1e-9));
        }
    }

    @Test
    void verticalShareOfAClimbingLegIsLimitedByTheClimbRate() {
        SCurve c = new SCurve();
        // 40 m north while climbing 20 m: the climb limit 2.5 m/s caps the speed along the leg at 2.5/sin
        c.planTrack(0, 0, 0, 40, 0, 20, SPEED, 2.5, 1.5, ACCEL, 1, SNAP, JERK);
        assertThat(c.speedMax()).isCloseTo(2.5 * Math.sqrt(40 * 40 + 20 * 20) / 20, offset(1e-9));
        assertThat(c.accelMax()).isCloseTo(1 * Math.sqrt(2000) / 20, offset(1e-9));
    }

    @Test
    void slowingDownWhileCruisingKeepsTheTrajectoryContinuousAndEndsOnTheDestination() {
        SCurve c = northLeg(300);
        Target t = new Target();
        SCurve none = new SCurve();
        double dt = 0.01;
        double prevS = 0;
        double prevV = 0;
        boolean changed = false;
        while (!c.finished()) {
            if (!changed && c.timeElapsed() >= 12) {
                c.setSpeedMax(3, 2.5, 1.5);
                changed = true;
            }
            t.set(0, 0, 0, 0, 0, 0, 0, 0, 0);
            c.advanceTargetAlongTrack(none, none, 2, 5, false, dt, t);
            assertThat(Math.abs(t.px - prevS)).as("no jump in position").isLessThan(SPEED * dt + 1e-6);
            assertThat(Math.abs(t.vx - prevV)).as("no jump in speed").isLessThan(ACCEL * dt + 1e-6);
            prevS = t.px;
            prevV = t.vx;
            if (c.timeElapsed() > 30 && c.timeElapsed() < 60) {
                assertThat(t.vx).as("cruising at the new speed").isCloseTo(3, offset(1e-6));
            }
        }
        assertThat(t.px).isCloseTo(300, offset(1e-6));
        assertThat(t.vx).isCloseTo(0, offset(1e-9));
    }

    @Test
    void aPassThroughCornerStartsTheNextLegEarlyRoundsItWithinTheRadiusAndFinishesHalfWayRound() {
        SCurve prev = new SCurve();
        SCurve leg = new SCurve();
        SCurve next = new SCurve();
        leg.planTrack(0, 0, 10, 60, 0, 10, SPEED, 2.5, 1.5, ACCEL, 1, SNAP, JERK);
        next.planTrack(60, 0, 10, 60, 60, 10, SPEED, 2.5, 1.5, ACCEL, 1, SNAP, JERK);
        Target t = new Target();
        double dt = 0.0025;
        double closest = Double.MAX_VALUE;
        double speedThere = 0;
        double time = 0;
        boolean done = false;
        while (!done && time < 60) {
            t.set(0, 0, 10, 0, 0, 0, 0, 0, 0);
            done = leg.advanceTargetAlongTrack(prev, next, 2, 5, true, dt, t);
            time += dt;
            double d = Math.hypot(t.px - 60, t.py);
            if (d < closest) {
                closest = d;
                speedThere = Math.hypot(t.vx, t.vy);
            }
        }
        assertThat(done).isTrue();
        assertThat(next.timeElapsed()).as("the next leg started before this one ended").isPositive();
        assertThat(time).as("finished before this leg's own end").isLessThan(leg.timeEnd());
        // each step adds dt to the next leg's time and takes dt off this leg's: they meet within 2·dt
        assertThat(next.timeElapsed()).as("half way through the overlap").isCloseTo(leg.timeRemaining(), offset(2 * dt));
        // the overlap starts as soon as the turn's midpoint would come within the radius: it passes at the radius
        assertThat(closest).as("corner cut by the waypoint radius").isCloseTo(2, offset(0.01));
        assertThat(speedThere).as("corner flown through, slower than cruise").isBetween(1.0, 9.0);
    }

    @Test
    void aLegEnteredAtSpeedStartsAtThatSpeedButNeverAboveItsOwnPeak() {
        SCurve c = northLeg(60);
        assertThat(c.setOriginSpeedMax(5)).isEqualTo(5);
        c.evaluate(0);
        assertThat(c.v()).isCloseTo(5, offset(1e-9));
        c.evaluate(c.timeEnd());
        assertThat(c.s()).isCloseTo(60, offset(1e-9));
        assertThat(c.v()).isZero();
        SCurve shortLeg = northLeg(20);
        shortLeg.evaluate(shortLeg.timeEnd() / 2);
        double peak = shortLeg.v();
        assertThat(shortLeg.setOriginSpeedMax(9)).as("capped at the leg's peak").isCloseTo(peak, offset(1e-9));
    }

    @Test
    void zeroLengthLegIsFinishedAtOnce() {
        SCurve c = northLeg(0);
        assertThat(c.planned()).isFalse();
        assertThat(c.finished()).isTrue();
        assertThat(c.timeEnd()).isZero();
    }

    @Test
    void squareRootControllerStopsExactlyWithTheGivenDeceleration() {
        // beyond the linear zone: v^2 = 2 a (e - lim/(2 p^2))
        double v = Shaping.sqrtController(20, 1, 2);
        assertThat(v * v).isCloseTo(2 * 2 * (20 - 1), offset(1e-9));
        assertThat(Shaping.sqrtController(0.5, 1, 2)).isCloseTo(0.5, offset(1e-12));
        assertThat(Shaping.sqrtController(-20, 1, 2)).isCloseTo(-v, offset(1e-12));
        assertThat(Shaping.stoppingDistance(v, 1, 2)).isCloseTo(20, offset(1e-9));
    }
}
