package org.ardusim.radio;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;
import org.ardusim.time.ExperimentClock;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/**
 * The paper's load on real threads and the real clock: 50 UAVs, all in range, each sending 705 B
 * five times a second for 10 s, with carrier sensing and collision detection. Whatever the
 * scheduler does, the percentages the medium reports must equal an offline recomputation from the
 * logged transmission intervals alone.
 */
@Timeout(value = 90, unit = TimeUnit.SECONDS)
class RealThreadsMediumTest {

    private static final int UAVS = 50;
    private static final long PERIOD_NANOS = 200_000_000L; // 5 packets/s
    private static final long DURATION_NANOS = 10_000_000_000L;
    private static final int PAYLOAD = 705;

    @Test
    void fiftyUavsReportCarrierSenseAndCollisionRatesEqualToAnOfflineRecomputation() throws Exception {
        ExperimentClock clock = ExperimentClock.wall();
        Recorder log = new Recorder();
        // buffers large enough that even a receiver thread starved for minutes drops nothing, so that
        // every outcome is decided by timing alone and can be recomputed from the intervals
        RadioConfig config = RadioConfig.defaults().withChannel("UNRESTRICTED", 0).withSeed(2026)
                .withBufferBytes(64 << 20);
        SimulatedMedium medium = new SimulatedMedium(config, UAVS, null, clock, log);
        List<Thread> receivers = new ArrayList<>();
        List<Thread> senders = new ArrayList<>();
        List<Throwable> failures = java.util.Collections.synchronizedList(new ArrayList<>());
        long t0 = clock.nanoTime() + 50_000_000L;
        SplittableRandom phases = new SplittableRandom(11);
        for (int i = 0; i < UAVS; i++) {
            Radio radio = medium.radio(i);
            Thread rx = new Thread(() -> {
                try {
                    while (true) {
                        radio.receive();
                    }
                } catch (RadioClosedException | InterruptedException expected) {
                    // the medium was closed: done
                } catch (Throwable t) {
                    failures.add(t);
                }
            }, "rx-" + i);
            long phase = phases.nextLong(PERIOD_NANOS);
            Thread tx = new Thread(() -> {
                try {
                    byte[] payload = new byte[PAYLOAD];
                    for (long next = t0 + phase; next < t0 + DURATION_NANOS; next += PERIOD_NANOS) {
                        long wait;
                        while ((wait = next - clock.nanoTime()) > 0) {
                            LockSupport.parkNanos(wait); // the traffic generator's own schedule, not synchronisation
                        }
                        radio.send(payload);
                    }
                } catch (Throwable t) {
                    failures.add(t);
                }
            }, "tx-" + i);
            receivers.add(rx);
            senders.add(tx);
        }
        receivers.forEach(Thread::start);
        senders.forEach(Thread::start);
        for (Thread t : senders) {
            t.join();
        }
        List<Recorder.Tx> frames = log.transmissions();
        long lastEnd = frames.stream().mapToLong(Recorder.Tx::endNanos).max().orElseThrow();
        while (clock.nanoTime() <= lastEnd) {
            Thread.onSpinWait(); // at most one airtime: every frame has ended once the clock passed the last end
        }
        RadioStats total = medium.totalStats();
        medium.close();
        for (Thread t : receivers) {
            t.join();
        }
        assertThat(failures).isEmpty();

        Offline offline = Offline.recompute(frames, UAVS);
        double csMedium = total.carrierSensePercent();
        double cdMedium = total.collisionPercent();
        System.out.printf("50 UAVs, 10 s: %d frames; CS %.3f %% (offline %.3f %%), CD %.3f %% (offline %.3f %%); %s%n",
                frames.size(), csMedium, offline.csPercent(), cdMedium, offline.cdPercent(), total);

        assertThat(frames).hasSizeGreaterThan(UAVS * 45); // ~50 frames per UAV
        assertThat(total.sent()).isEqualTo(frames.size());
        assertThat(total.inFlight()).isZero();
        assertThat(total.droppedBufferFull()).as("receivers keep up, so no buffer drops").isZero();
        assertThat(total.outcomesAccounted()).isEqualTo(total.potentiallyReceived());
        assertThat(csMedium).as("load of 26 %% makes senders wait").isGreaterThan(5.0);
        assertThat(offline.collided()).as("simultaneous starts collide").isPositive();
        assertThat(csMedium).isCloseTo(offline.csPercent(), within(0.5));
        assertThat(cdMedium).isCloseTo(offline.cdPercent(), within(0.5));
        // and not just close: the decisions are exact, so the counts are the same
        assertThat(total.waitedCarrier()).isEqualTo(offline.waited());
        assertThat(total.collided()).isEqualTo(offline.collided());
    }

    /** CS and CD recomputed from (sender, request, start, end) of every frame, knowing nothing of the medium. */
    record Offline(long frames, long waited, long reached, long collided) {

        double csPercent() {
            return 100.0 * waited / frames;
        }

        double cdPercent() {
            return 100.0 * collided / reached;
        }

        static Offline recompute(List<Recorder.Tx> log, int uavs) {
            List<Recorder.Tx> byStart = new ArrayList<>(log);
            byStart.sort(Comparator.comparingLong(Recorder.Tx::startNanos));
            long[] starts = byStart.stream().mapToLong(Recorder.Tx::startNanos).toArray();
            // each sender's frames in order: a send may start only after the previous one ended
            long[] ownEnd = new long[uavs];
            java.util.Arrays.fill(ownEnd, Long.MIN_VALUE);
            List<Recorder.Tx> bySenderOrder = new ArrayList<>(log);
            bySenderOrder.sort(Comparator.comparingLong(Recorder.Tx::startNanos));
            long waited = 0;
            for (Recorder.Tx f : bySenderOrder) {
                long ready = Math.max(f.requestNanos(), ownEnd[f.sender()]);
                ownEnd[f.sender()] = f.endNanos();
                // carrier sensed at 'ready': another sender's frame started before and ends after it
                boolean busy = false;
                for (int j = upperBound(starts, ready) - 1; j >= 0 && starts[j] >= ready - Airtime.MAX_NANOS; j--) {
                    Recorder.Tx g = byStart.get(j);
                    if (g.sender() != f.sender() && g.startNanos() < ready && g.endNanos() > ready) {
                        busy = true;
                        break;
                    }
                }
                if (busy) {
                    waited++;
                }
            }
            // at every other UAV r: lost while r transmitted if r sent an overlapping frame; otherwise
            // collided if any other frame overlaps
            long reached = 0;
            long collided = 0;
            for (Recorder.Tx f : byStart) {
                Set<Integer> overlappingSenders = new HashSet<>();
                int from = lowerBound(starts, f.startNanos() - Airtime.MAX_NANOS);
                for (int j = from; j < starts.length && starts[j] < f.endNanos(); j++) {
                    Recorder.Tx g = byStart.get(j);
                    if (g != f && g.startNanos() < f.endNanos() && f.startNanos() < g.endNanos()) {
                        overlappingSenders.add(g.sender());
                    }
                }
                long receivers = uavs - 1;
                reached += receivers;
                if (!overlappingSenders.isEmpty()) {
                    collided += receivers - overlappingSenders.size();
                }
            }
            return new Offline(log.size(), waited, reached, collided);
        }

        private static int upperBound(long[] a, long key) {
            int lo = 0;
            int hi = a.length;
            while (lo < hi) {
                int mid = (lo + hi) >>> 1;
                if (a[mid] <= key) {
                    lo = mid + 1;
                } else {
                    hi = mid;
                }
            }
            return lo;
        }

        private static int lowerBound(long[] a, long key) {
            int lo = 0;
            int hi = a.length;
            while (lo < hi) {
                int mid = (lo + hi) >>> 1;
                if (a[mid] < key) {
                    lo = mid + 1;
                } else {
                    hi = mid;
                }
            }
            return lo;
        }
    }
}
