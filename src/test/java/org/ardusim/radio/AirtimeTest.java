package org.ardusim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class AirtimeTest {

    @Test
    void paperPacketOf705BytesTakes1052Microseconds() {
        assertThat(Airtime.nanos(705)).isEqualTo(1_052_000);
    }

    @Test
    void emptyPayloadStillCarriesSixtyFourBytesOfHeaders() {
        // 16 + 8*64 + 6 = 534 bits -> 23 symbols
        assertThat(Airtime.nanos(0)).isEqualTo(20_000 + 23 * 4_000);
    }

    @Test
    void partialSymbolsAreRoundedUpNotDown() {
        // 100 B: 16 + 8*164 + 6 = 1334 bits = 55.58 symbols -> 56
        assertThat(Airtime.nanos(100)).isEqualTo(20_000 + 56 * 4_000);
        // 1 B more adds 8 bits: 1342 bits = 55.9 symbols -> still 56
        assertThat(Airtime.nanos(101)).isEqualTo(20_000 + 56 * 4_000);
        // 102 B: 1350 bits = 56.25 -> 57
        assertThat(Airtime.nanos(102)).isEqualTo(20_000 + 57 * 4_000);
    }

    @Test
    void largestPayloadTakes2072Microseconds() {
        // 16 + 8*1536 + 6 = 12310 bits -> 513 symbols
        assertThat(Airtime.nanos(Radio.MAX_PAYLOAD_BYTES)).isEqualTo(2_072_000).isEqualTo(Airtime.MAX_NANOS);
    }

    @Test
    void negativeLengthIsRefused() {
        assertThatThrownBy(() -> Airtime.nanos(-1)).isInstanceOf(IllegalArgumentException.class);
    }
}
