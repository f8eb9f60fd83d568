package org.ardusim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

class ChannelModelTest {

    private static final int DRAWS = 100_000;

    @ParameterizedTest(name = "at {0} m")
    @ValueSource(doubles = {0, 100, 500, 1000, 1349.9})
    void wifiEmpiricalLossRateIsWithinOnePointOfThePolynomial(double distanceM) {
        ChannelModel wifi = new Wifi80211aChannel();
        double expected = Math.min(1.0, 5.335e-7 * distanceM * distanceM + 3.395e-5 * distanceM);
        SplittableRandom random = new SplittableRandom(42);
        int lost = 0;
        for (int i = 0; i < DRAWS; i++) {
            if (!wifi.delivers(distanceM, random)) {
                lost++;
            }
        }
        assertThat(100.0 * lost / DRAWS).isCloseTo(100.0 * expected, within(1.0));
    }

    @Test
    void wifiLosesEverythingFrom1350Metres() {
        ChannelModel wifi = new Wifi80211aChannel();
        SplittableRandom random = new SplittableRandom(7);
        int delivered = 0;
        for (int i = 0; i < DRAWS; i++) {
            if (wifi.delivers(1350.0, random) || wifi.delivers(2000.0, random)) {
                delivered++;
            }
        }
        assertThat(delivered).isZero();
        assertThat(wifi.lossProbability(1350.0)).isEqualTo(1.0);
        assertThat(wifi.lossProbability(0.0)).isEqualTo(0.0);
        assertThat(wifi.lossProbability(1000.0)).isCloseTo(0.5335 + 0.03395, within(1e-12));
    }

    @Test
    void fixedRangeDeliversUpToAndIncludingTheRangeAndNothingBeyond() {
        ChannelModel fixed = new FixedRangeChannel(800);
        SplittableRandom random = new SplittableRandom(1);
        assertThat(fixed.delivers(0.0, random)).isTrue();
        assertThat(fixed.delivers(799.999, random)).isTrue();
        assertThat(fixed.delivers(800.0, random)).isTrue();
        assertThat(fixed.delivers(800.001, random)).isFalse();
        assertThat(fixed.delivers(5000, random)).isFalse();
        assertThat(fixed.maxRangeM()).isEqualTo(800.0);
    }

    @Test
    void unrestrictedDeliversAtAnyDistanceAndIgnoresPositions() {
        ChannelModel free = new UnrestrictedChannel();
        SplittableRandom random = new SplittableRandom(1);
        assertThat(free.delivers(1e9, random)).isTrue();
        assertThat(free.rangeLimited()).isFalse();
    }

    @Test
    void modelsAreChosenByNameIgnoringCase() {
        assertThat(ChannelModels.byName("unrestricted", 0)).isInstanceOf(UnrestrictedChannel.class);
        assertThat(ChannelModels.byName("FIXED_RANGE", 300)).isInstanceOfSatisfying(FixedRangeChannel.class,
                m -> assertThat(m.rangeM()).isEqualTo(300));
        assertThat(ChannelModels.byName(" wifi_80211a ", 0)).isInstanceOf(Wifi80211aChannel.class);
    }

    @Test
    void unknownModelNameIsRefusedListingTheKnownOnes() {
        assertThatThrownBy(() -> ChannelModels.byName("FRIIS", 0))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("FRIIS").hasMessageContaining("WIFI_80211A");
    }

    @Test
    void fixedRangeNeedsAPositiveRange() {
        assertThatThrownBy(() -> new FixedRangeChannel(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("positive");
    }
}
