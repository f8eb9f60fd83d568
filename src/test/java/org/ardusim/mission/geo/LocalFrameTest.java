package org.ardusim.mission.geo;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class LocalFrameTest {
    /**
     * {origin lat, lon, h, point lat, lon, h, east, north, up} with ENU in metres. Produced independently with
     * PROJ 9.5.1 through pyproj 3.7.2 (pip install pyproj), pipeline
     * "+proj=cart +ellps=WGS84" then "+proj=topocentric +ellps=WGS84 +lat_0 +lon_0 +h_0", printed to 0.1 mm.
     * Origins: Valencia (the default home), Sydney (southern hemisphere), Reykjavik (64 N); points 100 m to 20 km.
     */
    private static final double[][] PROJ_REFERENCE = {
            {39.482, -0.346, 0.0, 39.4829, -0.346, 25.0, 0.0000, 99.9226, 24.9992},  // 0.1 km
            {39.482, -0.346, 0.0, 39.482, -0.3341761, 0.0, 1017.2763, 0.0667, -0.0810},  // 1.0 km
            {39.482, -0.346, 0.0, 39.5276, -0.3775305, 120.0, -2711.0240, 5063.3153, 117.4096},  // 5.7 km
            {39.482, -0.346, 0.0, 39.3919, -0.346, 5.0, -0.0000, -10003.2511, -2.8652},  // 10.0 km
            {39.482, -0.346, 0.0, 39.6093, -0.1787469, 300.0, 14364.1068, 14147.5843, 268.1167},  // 20.2 km
            {39.482, -0.346, 0.0, 39.482, -0.5825797, 50.0, -20354.3782, 26.7195, 17.5659},  // 20.4 km
            {39.482, -0.346, 0.0, 39.4841, -0.3454947, 10.0, 43.4725, 233.1524, 9.9956},  // 0.2 km
            {-33.8568, 151.2153, 40.0, -33.8559, 151.2153, 25.0, -0.0000, 99.8282, -15.0008},  // 0.1 km
            {-33.8568, 151.2153, 40.0, -33.8568, 151.2262895, 0.0, 1016.9631, -0.0543, -40.0810},  // 1.0 km
            {-33.8568, 151.2153, 40.0, -33.8112, 151.1859948, 120.0, -2713.3805, 5057.6326, 77.4110},  // 5.7 km
            {-33.8568, 151.2153, 40.0, -33.9469, 151.2153, 5.0, -0.0000, -9993.9511, -42.8580},  // 10.0 km
            {-33.8568, 151.2153, 40.0, -33.7295, 151.3707491, 300.0, 14407.1518, 14109.7114, 228.0834},  // 20.2 km
            {-33.8568, 151.2153, 40.0, -33.8568, 150.995417, 50.0, -20347.9771, -21.7525, -22.4239},  // 20.3 km
            {-33.8568, 151.2153, 40.0, -33.8547, 151.2157696, 10.0, 43.4577, 232.9318, -30.0044},  // 0.2 km
            {64.1466, -21.9426, 10.0, 64.1475, -21.9426, 25.0, 0.0000, 100.3320, 14.9992},  // 0.1 km
            {64.1466, -21.9426, 10.0, 64.1466, -21.9216722, 0.0, 1018.6651, 0.1674, -10.0811},  // 1.0 km
            {64.1466, -21.9426, 10.0, 64.1922, -21.9984076, 120.0, -2712.0406, 5084.7698, 107.4011},  // 5.8 km
            {64.1466, -21.9426, 10.0, 64.0565, -21.9426, 5.0, 0.0000, -10044.2538, -12.8975},  // 10.0 km
            {64.1466, -21.9426, 10.0, 64.2739, -21.6465696, 300.0, 14343.9324, 14225.4806, 258.0751},  // 20.2 km
            {64.1466, -21.9426, 10.0, 64.1466, -22.3613355, 50.0, -20382.0183, 67.0250, 7.5218},  // 20.4 km
            {64.1466, -21.9426, 10.0, 64.1487, -21.9417056, 10.0, 43.5319, 234.1079, -0.0044},  // 0.2 km
    };

    /** Metres: one centimetre is the promise; the measured error is far below (see docs/missions.md). */
    private static final double CM = 0.01;

    @Test
    void geodeticToEnuMatchesProjWithinACentimetreUpTo20Km() {
        for (double[] r : PROJ_REFERENCE) {
            LocalFrame frame = new LocalFrame(new GeoPoint(r[0], r[1], r[2]));
            EnuPoint enu = frame.toEnu(new GeoPoint(r[3], r[4], r[5]));
            assertThat(enu.eastM()).as("east of %s,%s", r[3], r[4]).isCloseTo(r[6], within(CM));
            assertThat(enu.northM()).as("north of %s,%s", r[3], r[4]).isCloseTo(r[7], within(CM));
            assertThat(enu.upM()).as("up of %s,%s", r[3], r[4]).isCloseTo(r[8], within(CM));
        }
    }

    @Test
    void enuToGeodeticMatchesProjWithinACentimetreUpTo20Km() {
        for (double[] r : PROJ_REFERENCE) {
            LocalFrame frame = new LocalFrame(new GeoPoint(r[0], r[1], r[2]));
            GeoPoint p = frame.toGeo(r[6], r[7], r[8]);
            EnuPoint back = frame.toEnu(p);
            // compare as positions: the reference is the exact point, so measure the distance in metres
            EnuPoint expected = frame.toEnu(new GeoPoint(r[3], r[4], r[5]));
            assertThat(Math.hypot(back.eastM() - expected.eastM(), back.northM() - expected.northM()))
                    .isLessThan(CM);
            assertThat(p.latDeg()).isCloseTo(r[3], within(1e-7));
            assertThat(p.lonDeg()).isCloseTo(r[4], within(1e-7));
            assertThat(p.altM()).isCloseTo(r[5], within(CM));
        }
    }

    @Test
    void roundTripThroughEnuIsExactToAMillimetre() {
        LocalFrame frame = new LocalFrame(new GeoPoint(39.482, -0.346, 12));
        for (double east = -20_000; east <= 20_000; east += 2_500) {
            for (double north = -20_000; north <= 20_000; north += 2_500) {
                GeoPoint p = frame.toGeo(east, north, 30);
                EnuPoint back = frame.toEnu(p);
                assertThat(back.eastM()).isCloseTo(east, within(1e-3));
                assertThat(back.northM()).isCloseTo(north, within(1e-3));
                assertThat(back.upM()).isCloseTo(30, within(1e-3));
            }
        }
    }

    @Test
    void originIsAtZeroAndOneArcSecondNorthIsAbout31Metres() {
        LocalFrame frame = new LocalFrame(new GeoPoint(39.482, -0.346, 0));
        EnuPoint origin = frame.toEnu(frame.origin());
        assertThat(origin.horizontalM()).isLessThan(1e-9);
        assertThat(frame.toEnu(GeoPoint.of(39.482 + 1 / 3600.0, -0.346)).northM()).isCloseTo(30.85, within(0.05));
    }

    @Test
    void ecefRoundTripIsExactAtThePolesAndAtAltitude() {
        for (GeoPoint p : new GeoPoint[] {new GeoPoint(90, 0, 100), new GeoPoint(-90, 0, 0),
            new GeoPoint(0, 180, 10_000), new GeoPoint(-45.5, -120.25, -50), new GeoPoint(39.482, -0.346, 30)}) {
            GeoPoint back = Ecef.fromGeo(p).toGeo();
            assertThat(back.latDeg()).isCloseTo(p.latDeg(), within(1e-11));
            assertThat(back.altM()).isCloseTo(p.altM(), within(1e-4));
            if (Math.abs(p.latDeg()) < 90) {
                assertThat(back.lonDeg()).isCloseTo(p.lonDeg(), within(1e-11));
            }
        }
    }

    @Test
    void horizontalDistanceIgnoresAltitude() {
        GeoPoint a = new GeoPoint(39.482, -0.346, 0);
        GeoPoint b = new LocalFrame(a).toGeo(300, 400, 0).withAltM(100);
        assertThat(a.horizontalDistanceM(b)).isCloseTo(500, within(1e-3));
    }
}
