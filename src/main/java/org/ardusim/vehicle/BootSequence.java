package org.ardusim.vehicle;

/**
 * The vehicle's way from power-on to ready to arm, as ArduCopter SITL 4.7 goes it (measured by scripts/conformance:
 * boot ends at 2.5 s, the EKF starts at 3.6 s, its attitude is aligned at 6.1 s, the GPS has a fix at 10.1 s and
 * the EKF uses GPS at 41.6 s), compressed or stretched so that the last stage falls at the configured readiness
 * delay ({@code FleetConfig.gpsLockDelayS}). One explicit state machine; the stage decides what EKF_STATUS_REPORT,
 * GPS_RAW_INT, HEARTBEAT and SYS_STATUS say.
 *
 * <pre>
 *   BOOT --2.5--> EKF_STARTING --6.1--> EKF_ALIGNED --10.1--> GPS_FIX --41.6--> READY      (SITL seconds)
 * </pre>
 */
final class BootSequence {
    /** Stages, in order. */
    enum Stage {
        /** ArduPilot initialising: heartbeat system_status BOOT. */
        BOOT(0, 0x0400, 0),
        /** Initialised (STANDBY); the EKF is not running yet (flags: uninitialised). */
        EKF_STARTING(2.5, 0x0400, 0),
        /** The EKF has attitude and vertical estimates, no horizontal position (constant-position mode). */
        EKF_ALIGNED(6.1, 0x00a7, 0),
        /** The GPS has a fix (SITL's simulated GPS reports RTK fixed, 6); the EKF does not use it yet. */
        GPS_FIX(10.1, 0x00a7, 6),
        /** The EKF uses GPS: origin set, position estimate, ready to arm. */
        READY(SITL_READY_S, 0x033f, 6);

        /** When SITL reached this stage (s after boot). */
        final double sitlS;
        final int ekfFlags;
        final int gpsFixType;

        Stage(double sitlS, int ekfFlags, int gpsFixType) {
            this.sitlS = sitlS;
            this.ekfFlags = ekfFlags;
            this.gpsFixType = gpsFixType;
        }
    }

    /** When SITL's EKF started using GPS (s after boot). */
    static final double SITL_READY_S = 41.6;

    /** Stage.values() once: it copies the array, and this runs at every physics step of every vehicle. */
    private static final Stage[] STAGES = Stage.values();

    private final double scale;
    private Stage stage = Stage.BOOT;

    /** @param readyDelayS when READY is reached (vehicle seconds after boot); 0 is ready at once */
    BootSequence(double readyDelayS) {
        this.scale = Math.max(0, readyDelayS) / SITL_READY_S;
    }

    /** Moves on to the stage due at {@code timeS}; returns the stage entered, or null when nothing changed. */
    Stage update(double timeS) {
        Stage[] all = STAGES;
        for (int i = all.length - 1; i > stage.ordinal(); i--) {
            if (timeS >= all[i].sitlS * scale) {
                stage = all[stage.ordinal() + 1];
                return stage;
            }
        }
        return null;
    }

    Stage stage() {
        return stage;
    }

    boolean ready() {
        return stage == Stage.READY;
    }

    boolean initialised() {
        return stage != Stage.BOOT;
    }
}
