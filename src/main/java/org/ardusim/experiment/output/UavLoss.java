package org.ardusim.experiment.output;

import java.util.Locale;
import java.util.Objects;

/**
 * A UAV whose link to its flight controller was lost during the run (no heartbeat for three periods, the socket
 * closed, its SITL process gone).
 *
 * @param atS         experiment seconds from the start of the test when it was lost (negative: before the test)
 * @param reason      why the Controller declared it lost ({@code no heartbeat for 3.0 s}, {@code SITL process
 *                    exited with code 137})
 * @param regainedAtS when heartbeats came back, {@code NaN} when they never did
 */
public record UavLoss(double atS, String reason, double regainedAtS) {
    public UavLoss {
        Objects.requireNonNull(reason, "reason");
    }

    public boolean regained() {
        return !Double.isNaN(regainedAtS);
    }

    /** {@code lost at 42.1 s (no heartbeat for 3.0 s), not regained}. */
    public String describe() {
        String when = atS < 0 ? "before the test" : String.format(Locale.ROOT, "at %.1f s", atS);
        return "lost " + when + " (" + reason + "), " + (regained()
                ? String.format(Locale.ROOT, "regained at %.1f s", regainedAtS) : "not regained");
    }
}
