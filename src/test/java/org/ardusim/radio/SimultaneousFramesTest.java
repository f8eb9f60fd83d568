package org.ardusim.radio;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;
import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Frames that start at one instant are offered receiver by receiver when the range is unlimited (one visit of each
 * receiver for all of them) and one frame after the other when it is limited. The same traffic — real sender and
 * receiver threads in virtual time, busy enough that most sends defer to a busy end shared with others — must give
 * the same frames and the same outcome of every frame at every receiver on both paths: UNRESTRICTED against
 * FIXED_RANGE with a range that reaches everyone.
 */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class SimultaneousFramesTest {

    private static final int UAVS = 12;
    private static final long TEST_NANOS = 2_000_000_000L;

    private record Run(List<Recorder.Tx> frames, List<Recorder.Rx> outcomes) {
    }

    @ParameterizedTest(name = "carrier sensing {0}, collision detection {1}, DCF {2}")
    @CsvSource({"true, true, false", "true, false, false", "true, true, true"})
    void framesStartingTogetherGetTheSameOutcomesAsOneAfterTheOther(boolean cs, boolean cd, boolean dcf)
            throws Exception {
        RadioConfig base = RadioConfig.defaults().withCarrierSensing(cs).withCollisionDetection(cd).withDcf(dcf)
                .withBufferBytes(6000).withSeed(11);
        Run together = run(base.withChannel("UNRESTRICTED", 0));
        Run oneByOne = run(base.withChannel("FIXED_RANGE", 10_000));

        Map<Long, Long> framesPerStart = together.frames().stream()
                .collect(Collectors.groupingBy(Recorder.Tx::startNanos, Collectors.counting()));
        if (cs && !dcf) {
            assertThat(framesPerStart.values()).as("instants where three or more frames start")
                    .filteredOn(n -> n >= 3).hasSizeGreaterThan(20);
        }
        assertThat(together.outcomes()).extracting(Recorder.Rx::outcome)
                .contains(ReceptionOutcome.RECEIVED, ReceptionOutcome.LOST_TRANSMITTING,
                        cd ? ReceptionOutcome.COLLIDED : ReceptionOutcome.RECEIVED);
        assertThat(together.frames()).hasSizeGreaterThan(200).isEqualTo(oneByOne.frames());
        assertThat(together.outcomes()).isEqualTo(oneByOne.outcomes());
    }

    /** 12 UAVs 30 m apart, each sending 1-1200 B every 0.2-3 ms, three of them reading, for 2 s of virtual time. */
    private static Run run(RadioConfig config) throws Exception {
        ExperimentClock clock = ExperimentClock.virtual();
        Recorder rec = new Recorder();
        double[][] where = new double[UAVS][];
        for (int i = 0; i < UAVS; i++) {
            where[i] = new double[] {30.0 * i, 0, 20};
        }
        List<Thread> threads = new ArrayList<>();
        clock.attach();
        try (SimulatedMedium m = new SimulatedMedium(config, UAVS, PositionSource.fixed(where), clock, rec)) {
            for (int u = 0; u < UAVS; u++) {
                int uav = u;
                threads.add(clock.newThread("sender-" + u, () -> {
                    SplittableRandom r = new SplittableRandom(100 + uav);
                    try {
                        while (true) {
                            clock.sleepUntil(clock.nanoTime() + r.nextLong(200_000, 3_000_000));
                            m.radio(uav).send(new byte[1 + r.nextInt(1200)]);
                        }
                    } catch (InterruptedException | RadioClosedException e) {
                        // the test is over
                    }
                }));
                if (u < 3) {
                    threads.add(clock.newThread("listener-" + u, () -> {
                        try {
                            while (true) {
                                m.radio(uav).receive();
                            }
                        } catch (InterruptedException | RadioClosedException e) {
                            // the test is over
                        }
                    }));
                }
            }
            threads.forEach(Thread::start);
            clock.sleepUntil(TEST_NANOS);
            m.totalStats();   // decides what ended by now
            threads.forEach(Thread::interrupt);
            clock.detach();   // the threads end on their own turns
            for (Thread t : threads) {
                t.join(10_000);
                assertThat(t.isAlive()).as(t.getName() + " ended").isFalse();
            }
        }
        List<Recorder.Rx> decided = rec.outcomes().stream().filter(o -> o.atNanos() <= TEST_NANOS)
                .sorted(Comparator.comparingLong(Recorder.Rx::frameId).thenComparingInt(Recorder.Rx::receiver))
                .toList();
        List<Recorder.Tx> frames = rec.transmissions().stream().filter(t -> t.startNanos() <= TEST_NANOS).toList();
        return new Run(frames, decided);
    }
}
