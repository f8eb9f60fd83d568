package org.ardusim.protocol.followme;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;

/**
 * The followers' distances to their slots over time, as each follower computes it from what it knows: its own
 * position and the master's last broadcast (position, velocity, heading; whether it flies its route).
 * {@code formation.csv}: {@code uav,time_s,error_m,master_moving} (time from the start of the test). The
 * statistics cover the samples taken while the master flies its route ({@code master_moving} 1, from the master's
 * message), skipping each follower's first {@link #SETTLE_S} seconds of following.
 */
public final class FormationErrors {
    /** Seconds of following after which a follower is considered settled. */
    public static final double SETTLE_S = 2;

    record Sample(int uav, double timeS, double errorM, boolean masterMoving) {
    }

    private final List<Sample> samples = new CopyOnWriteArrayList<>();

    void add(int uav, double timeS, double errorM, boolean masterMoving) {
        samples.add(new Sample(uav, timeS, errorM, masterMoving));
    }

    /** Every sample so far, in the order they were taken. */
    List<Sample> samples() {
        return List.copyOf(samples);
    }

    boolean counts(Sample s) {
        return s.masterMoving() && s.timeS() >= SETTLE_S;
    }

    /** Mean error of UAV {@code uav} (NaN without samples); {@code uav} −1 for all followers. */
    public double meanM(int uav) {
        return samples.stream().filter(this::counts).filter(s -> uav < 0 || s.uav() == uav)
                .mapToDouble(Sample::errorM).average().orElse(Double.NaN);
    }

    /** Largest error of UAV {@code uav}; −1 for all followers. */
    public double maxM(int uav) {
        return samples.stream().filter(this::counts).filter(s -> uav < 0 || s.uav() == uav)
                .mapToDouble(Sample::errorM).max().orElse(Double.NaN);
    }

    /** Number of samples that count for the statistics. */
    public long countedSamples() {
        return samples.stream().filter(this::counts).count();
    }

    /** The statistics, overall and for each of {@code followers}. */
    String text(List<Integer> followers) {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT,
                "formation error while the master flies (after %.0f s settling): mean %.2f m, max %.2f m over %d"
                        + " samples", SETTLE_S, meanM(-1), maxM(-1), countedSamples()));
        for (int u : followers) {
            b.append(String.format(Locale.ROOT, "%nUAV %d: mean %.2f m, max %.2f m", u, meanM(u), maxM(u)));
        }
        return b.toString();
    }

    void write(Path file) throws IOException {
        StringBuilder b = new StringBuilder("uav,time_s,error_m,master_moving\n");
        for (Sample s : samples) {
            b.append(String.format(Locale.ROOT, "%d,%.2f,%.3f,%d%n", s.uav(), s.timeS(), s.errorM(),
                    s.masterMoving() ? 1 : 0));
        }
        Files.writeString(file, b);
    }
}
