package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

class CrcTest {

    @Test
    void theCheckValueOfCrc16Mcrf4xxIs0x6F91() {
        byte[] check = "123456789".getBytes(StandardCharsets.US_ASCII);
        assertThat(Crc.accumulate(check, 0, check.length, Crc.INITIAL)).isEqualTo(0x6F91);
    }

    @Test
    void byteStringAndArrayAccumulationAgree() {
        byte[] bytes = {(byte) 0xFD, 0x00, (byte) 0x80, 0x7F, (byte) 0xFF};
        int one = Crc.INITIAL;
        for (byte b : bytes) {
            one = Crc.accumulate(b, one);
        }
        assertThat(Crc.accumulate(bytes, 0, bytes.length, Crc.INITIAL)).isEqualTo(one);
        assertThat(Crc.accumulate("HEARTBEAT ", Crc.INITIAL))
                .isEqualTo(Crc.accumulate("HEARTBEAT ".getBytes(StandardCharsets.US_ASCII), 0, 10, Crc.INITIAL));
    }

    @Test
    void anOffsetSliceIsAccumulatedAlone() {
        byte[] check = "xx123456789yy".getBytes(StandardCharsets.US_ASCII);
        assertThat(Crc.accumulate(check, 2, 9, Crc.INITIAL)).isEqualTo(0x6F91);
    }

    @Test
    void theSlicedArrayChecksumEqualsTheBytewiseOneForEveryLengthAndOffset() {
        java.util.Random rnd = new java.util.Random(3);
        byte[] data = new byte[300];
        rnd.nextBytes(data);
        for (int len = 0; len <= 280; len++) {
            int off = rnd.nextInt(data.length - len + 1);
            int start = rnd.nextInt(0x10000);
            int bytewise = start;
            for (int i = off; i < off + len; i++) {
                bytewise = Crc.accumulate(data[i], bytewise);
            }
            assertThat(Crc.accumulate(data, off, len, start)).as("len %d", len).isEqualTo(bytewise);
        }
    }
}
