package org.ardusim.mavlink;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.lang.management.ManagementFactory;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.junit.jupiter.api.Test;

/**
 * Parsing and encoding allocate nothing per frame (the benchmark prints the exact figure; this test only guards
 * against a regression, with a margin for what the JIT and the test itself may allocate once).
 */
class AllocationTest {
    private static final int FRAMES = 200_000;
    private static final long MARGIN_BYTES = 64 * 1024;
    private static final GlobalPositionInt POSITION = new GlobalPositionInt(1_234_567L, 394_820_000, -3_460_000,
            35_000, 20_000, -150, -230, 12, 27_000);
    private static final CommandLong COMMAND = new CommandLong(1, 1, MavCmd.NAV_WAYPOINT, 0, 0f, 2f, 0f, 0f,
            39.482f, -0.346f, 30f);

    private long seqSum;

    private static com.sun.management.ThreadMXBean threads() {
        java.lang.management.ThreadMXBean t = ManagementFactory.getThreadMXBean();
        assumeTrue(t instanceof com.sun.management.ThreadMXBean, "this JVM cannot count allocated bytes");
        com.sun.management.ThreadMXBean s = (com.sun.management.ThreadMXBean) t;
        assumeTrue(s.isThreadAllocatedMemorySupported() && s.isThreadAllocatedMemoryEnabled(),
                "this JVM cannot count allocated bytes");
        return s;
    }

    @Test
    void parsingFramesAllocatesNothingPerFrame() {
        com.sun.management.ThreadMXBean threads = threads();
        byte[] stream = Frames.concat(MavlinkEncoder.toBytes(POSITION, 1, 1, 1), MavlinkEncoder.toBytes(COMMAND, 2, 1, 1));
        MavlinkParser parser = new MavlinkParser(f -> seqSum += f.seq() + f.reader().u8());
        for (int i = 0; i < FRAMES; i++) {
            parser.feed(stream, 0, stream.length);
        }
        long before = threads.getCurrentThreadAllocatedBytes();
        for (int i = 0; i < FRAMES; i++) {
            parser.feed(stream, 0, stream.length);
        }
        long allocated = threads.getCurrentThreadAllocatedBytes() - before;
        assertThat(parser.goodFrames()).isEqualTo(4L * FRAMES);
        assertThat(allocated).as("bytes allocated parsing %d frames", 2 * FRAMES).isLessThan(MARGIN_BYTES);
    }

    @Test
    void encodingFramesAllocatesNothingPerFrame() {
        com.sun.management.ThreadMXBean threads = threads();
        MavlinkEncoder encoder = new MavlinkEncoder(1, 1);
        byte[] out = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
        long sum = 0;
        for (int i = 0; i < FRAMES; i++) {
            sum += encoder.encode(POSITION, false, out, 0) + encoder.encode(COMMAND, i % 2 == 0, out, 0);
        }
        long before = threads.getCurrentThreadAllocatedBytes();
        for (int i = 0; i < FRAMES; i++) {
            sum += encoder.encode(POSITION, false, out, 0) + encoder.encode(COMMAND, i % 2 == 0, out, 0);
        }
        long allocated = threads.getCurrentThreadAllocatedBytes() - before;
        assertThat(sum).isPositive();
        assertThat(allocated).as("bytes allocated encoding %d frames", 2 * FRAMES).isLessThan(MARGIN_BYTES);
    }
}
