package org.ardusim.mission.geo;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.ardusim.mission.geo.UtmCoordinate.Hemisphere;
import org.junit.jupiter.api.Test;

class UtmTest {
    /**
     * {lat, lon, zone, south (1) or north (0), easting, northing}. Produced independently with PROJ 9.5.1
     * through pyproj 3.7.2: Transformer.from_crs("EPSG:4326", "EPSG:326zz" or "EPSG:327zz"), printed to 0.1 mm.
     * Both hemispheres, 13 zones, the Norway (32V) and Svalbard (33X) exceptions, points near the equator and
     * 2.9 degrees from a central meridian; the first two are the default home and the load-test destination.
     */
    private static final double[][] PROJ_REFERENCE = {
            {39.482, -0.346, 30, 0, 728262.9480, 4373629.6531},
            {39.5090244, -0.346, 30, 0, 728174.5070, 4376629.4564},
            {41.3874, 2.1686, 31, 0, 430488.6802, 4582097.0350},
            {60.3913, 5.3221, 32, 0, 297353.9327, 6700648.3452},
            {78.2232, 15.6267, 33, 0, 514278.7151, 8683355.4695},
            {-33.8568, 151.2153, 56, 1, 334900.5697, 6252288.7529},
            {-34.6037, -58.3816, 21, 1, 373317.5023, 6170036.1713},
            {-33.9249, 18.4241, 34, 1, 261881.5985, 6243182.3545},
            {-0.5, 36.8, 37, 1, 255143.7693, 9944693.9249},
            {-0.1807, -78.4678, 17, 1, 781861.4575, 9980007.5669},
            {39.482, -5.9, 30, 0, 250575.9526, 4374282.3025},
            {0.0001, 8.9, 32, 0, 488872.4980, 11.0530},
            {-45.8788, 170.5028, 59, 1, 461416.6951, 4919298.3367},
            {35.6762, 139.6503, 54, 0, 377855.7760, 3948874.3922},
            {19.4326, -99.1332, 14, 0, 486017.3309, 2148700.2198},
    };

    private static final double CM = 0.01;

    @Test
    void geodeticToUtmMatchesProjWithinACentimetre() {
        for (double[] r : PROJ_REFERENCE) {
            UtmCoordinate c = Utm.fromGeo(r[0], r[1]);
            assertThat(c.zone()).as("zone of %s,%s", r[0], r[1]).isEqualTo((int) r[2]);
            assertThat(c.hemisphere()).isEqualTo(r[3] == 1 ? Hemisphere.SOUTH : Hemisphere.NORTH);
            assertThat(c.eastingM()).as("easting of %s,%s", r[0], r[1]).isCloseTo(r[4], within(CM));
            assertThat(c.northingM()).as("northing of %s,%s", r[0], r[1]).isCloseTo(r[5], within(CM));
        }
    }

    @Test
    void utmToGeodeticMatchesProjWithinACentimetre() {
        for (double[] r : PROJ_REFERENCE) {
            GeoPoint p = Utm.toGeo(new UtmCoordinate((int) r[2], r[3] == 1 ? Hemisphere.SOUTH : Hemisphere.NORTH,
                    r[4], r[5]));
            // 1e-7 degrees is at most 1.1 cm; compare as a distance to be exact about it
            assertThat(p.horizontalDistanceM(GeoPoint.of(r[0], r[1]))).as("%s,%s", r[0], r[1]).isLessThan(CM);
        }
    }

    @Test
    void roundTripIsExactToAMillimetreAcrossAZoneAndBeyondIt() {
        for (double lat = -79.5; lat <= 83.5; lat += 3.7) {
            for (double dLon = -5.9; dLon <= 5.9; dLon += 0.59) {
                double lon = -3 + dLon; // zone 30, up to 2.9 degrees outside it on either side
                UtmCoordinate c = Utm.fromGeo(lat, lon, 30, lat < 0 ? Hemisphere.SOUTH : Hemisphere.NORTH);
                GeoPoint back = Utm.toGeo(c);
                assertThat(back.horizontalDistanceM(GeoPoint.of(lat, lon))).as("%s,%s", lat, lon).isLessThan(1e-3);
            }
        }
    }

    @Test
    void zonesFollowTheStandardRuleAndTheNorwayAndSvalbardExceptions() {
        assertThat(Utm.zoneOf(39.482, -0.346)).isEqualTo(30);
        assertThat(Utm.zoneOf(39.482, 0.346)).isEqualTo(31);
        assertThat(Utm.zoneOf(0, -180)).isEqualTo(1);
        assertThat(Utm.zoneOf(0, 179.99)).isEqualTo(60);
        assertThat(Utm.zoneOf(60, 5)).isEqualTo(32);
        assertThat(Utm.zoneOf(78, 10)).isEqualTo(33);
        assertThat(Utm.zoneOf(78, 40)).isEqualTo(37);
    }

    @Test
    void forcedZoneKeepsAnExperimentInOneGrid() {
        UtmCoordinate own = Utm.fromGeo(39.482, 0.001);
        UtmCoordinate forced = Utm.fromGeo(39.482, 0.001, 30, Hemisphere.NORTH);
        assertThat(own.zone()).isEqualTo(31);
        assertThat(forced.zone()).isEqualTo(30);
        assertThat(Utm.toGeo(forced).lonDeg()).isCloseTo(0.001, within(1e-9));
    }

    @Test
    void latitudesOutsideUtmAreRefusedWithTheRange() {
        assertThatThrownBy(() -> Utm.fromGeo(85, 0)).hasMessage("UTM covers latitudes 80 S to 84 N, got 85.0");
    }
}
