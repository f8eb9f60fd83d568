package org.ardusim.copter;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeoutException;
import java.util.function.Predicate;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mission.MissionItem;

/**
 * The command API of one UAV (the paper's Table 1 and what ArduSim users also rely on), for protocol code.
 *
 * <p>Every call exists twice: {@code xxxAsync} returns a {@link CompletableFuture} completed the moment the
 * vehicle's answer arrives (or the timeout, retries, link loss decide), and {@code xxx} blocks the calling
 * thread on it. Results say why ({@link CommandResult}); {@code result.ok()} is the paper's boolean. Every
 * future completes: nothing waits forever. Requests of one UAV run one at a time, in call order.
 * Never call a blocking form from a {@link CopterListener} (it runs on the link loop). The blocking forms wait
 * through {@link #waitFor}, which the Controller routes through the experiment clock.
 */
public interface Copter {
    /** ArduSim's UAV number. */
    int uavId();

    /** The latest telemetry snapshot; lock-free, never null. */
    Telemetry telemetry();

    /** The state machine's current state. */
    ControllerState state();

    void addListener(CopterListener listener);

    void removeListener(CopterListener listener);

    /** Completes when the vehicle's heartbeat and first position arrived (again after a loss). */
    CompletableFuture<Void> readyAsync();

    /** Completes when the vehicle's heartbeat arrived (again after a loss), position or not. */
    CompletableFuture<Void> linkUpAsync();

    /** Waits up to {@code timeout} for {@link #linkUpAsync()}; false on timeout or interruption. */
    default boolean awaitLinkUp(Duration timeout) {
        return awaitQuietly(linkUpAsync(), timeout);
    }

    /** Waits up to {@code timeout} for {@link #readyAsync()}; false on timeout or interruption. */
    default boolean awaitReady(Duration timeout) {
        return awaitQuietly(readyAsync(), timeout);
    }

    private boolean awaitQuietly(CompletableFuture<Void> f, Duration timeout) {
        try {
            waitFor(f, timeout.toNanos());
            return true;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        } catch (ExecutionException | TimeoutException | java.util.concurrent.CancellationException e) {
            return false;
        }
    }

    /**
     * How the blocking forms wait for one of this UAV's futures: at most {@code timeoutNanos} of experiment time
     * ({@link Long#MAX_VALUE}: until it completes). The Controller waits through its experiment clock, so that a
     * clock that must know every waiting thread (virtual time) does; this default is {@code Future.get} in wall
     * time, for copters outside an experiment.
     */
    default <T> T waitFor(CompletableFuture<T> future, long timeoutNanos)
            throws InterruptedException, ExecutionException, TimeoutException {
        return timeoutNanos == Long.MAX_VALUE ? future.get()
                : future.get(timeoutNanos, java.util.concurrent.TimeUnit.NANOSECONDS);
    }

    /** {@link #waitFor(CompletableFuture, long)} without a limit. */
    private <T> T waitFor(CompletableFuture<T> future) throws InterruptedException, ExecutionException {
        try {
            return waitFor(future, Long.MAX_VALUE);
        } catch (TimeoutException e) {
            throw new ExecutionException("a wait without a limit timed out", e);
        }
    }

    // ---- readiness --------------------------------------------------------------------------------------

    /**
     * Waits until the vehicle says it is ready to arm ({@link Telemetry#readyToArm}: pre-arm checks passing, EKF
     * using an absolute position, GPS fix, a position received): SUCCESS at once when it already is. After
     * {@code timeout}, TIMEOUT with the reason ({@link Readiness#why}), e.g. {@code UAV 2 not ready to arm after
     * 60 s: EKF not using GPS (flags 0x25): PreArm: Need Position Estimate}; when {@code runPreArmChecksOnTimeout}
     * it first asks the vehicle to run its checks ({@link #runPreArmChecksAsync}) so the reason names the check
     * failing now. LINK_LOST or CANCELLED as any wait.
     */
    CompletableFuture<CommandResult> readyToArmAsync(Duration timeout, boolean runPreArmChecksOnTimeout);

    /** {@link #readyToArmAsync(Duration, boolean)}, asking for the pre-arm report on timeout. */
    default CompletableFuture<CommandResult> readyToArmAsync(Duration timeout) {
        return readyToArmAsync(timeout, true);
    }

    /**
     * MAV_CMD_RUN_PREARM_CHECKS: ArduPilot runs its pre-arm checks and reports each failure as a STATUSTEXT
     * {@code PreArm: ...}. SUCCESS with those texts as the message, or "no PreArm failure reported" when none
     * came within the command timeout; BUSY when armed; UNSUPPORTED from a vehicle without the command.
     */
    CompletableFuture<CommandResult> runPreArmChecksAsync();

    // ---- simple CMD -------------------------------------------------------------------------------------

    /** Sets a parameter (PARAM_SET, confirmed by the PARAM_VALUE echo). */
    CompletableFuture<CommandResult> setParamAsync(String name, double value);

    /** Reads a parameter (PARAM_REQUEST_READ → PARAM_VALUE). */
    CompletableFuture<ParamResult> getParamAsync(String name);

    /** Switches flight mode (MAV_CMD_DO_SET_MODE with the ArduCopter mode number). */
    CompletableFuture<CommandResult> setModeAsync(CopterMode mode);

    /** Arms the motors (ArduCopter refuses with a PreArm reason when not ready). */
    CompletableFuture<CommandResult> armAsync();

    CompletableFuture<CommandResult> disarmAsync();

    /**
     * Takes off in GUIDED to {@code altitudeRelM} above home and completes when reached: within 1 m up to
     * 20 m, 5 % up to 50 m, 2.5 m above. Fails if the vehicle leaves GUIDED or disarms on the way.
     */
    CompletableFuture<CommandResult> takeOffAsync(double altitudeRelM);

    /** Changes the horizontal speed (MAV_CMD_DO_CHANGE_SPEED). */
    CompletableFuture<CommandResult> setSpeedAsync(double speedMps);

    /**
     * Makes {@code seq} the current mission item: MAV_CMD_DO_SET_MISSION_CURRENT → COMMAND_ACK (DENIED when the
     * vehicle has no such item), or MISSION_SET_CURRENT → MISSION_CURRENT(seq) on a vehicle without the command.
     */
    CompletableFuture<CommandResult> setCurrentWaypointAsync(int seq);

    /**
     * Guided goto (SET_POSITION_TARGET_GLOBAL_INT, altitude relative to home). Needs GUIDED. With
     * {@code untilReached} completes when within 1.5 m horizontally and 1 m vertically, else once sent.
     */
    CompletableFuture<CommandResult> moveToAsync(double latitudeDeg, double longitudeDeg, double altitudeRelM,
                                                 boolean untilReached);

    /** Guided velocity (SET_POSITION_TARGET_LOCAL_NED, NED m/s); ArduCopter stops after 3 s without an update. */
    CompletableFuture<CommandResult> moveVelocityAsync(double northMps, double eastMps, double downMps);

    /** Deletes the vehicle's mission (MISSION_CLEAR_ALL → MISSION_ACK). */
    CompletableFuture<CommandResult> clearMissionAsync();

    /** Switches to LAND. */
    CompletableFuture<CommandResult> landAsync();

    /** Switches to RTL. */
    CompletableFuture<CommandResult> returnToLaunchAsync();

    /** Sets home to a position (MAV_CMD_DO_SET_HOME, altitude AMSL). */
    CompletableFuture<CommandResult> setHomeAsync(double latitudeDeg, double longitudeDeg, double altitudeAmslM);

    /** Sets home to where the vehicle is. */
    CompletableFuture<CommandResult> setHomeHereAsync();

    /** Any other COMMAND_LONG (up to 7 params), with the same ACK, retries and reasons. */
    CompletableFuture<CommandResult> commandAsync(int command, float... params);

    // ---- throttle on (no ACK) ---------------------------------------------------------------------------

    /**
     * "Throttle on": overrides RC channel 3 with {@code pwm} (1500 holds altitude in LOITER/ALT_HOLD),
     * resent periodically until {@link #releaseRcAsync()}. No ACK exists: completes once sent.
     */
    CompletableFuture<CommandResult> setThrottleAsync(int pwm);

    /** Overrides RC channels 1..n (0 = release that channel, 65535 = leave it alone), resent until released. */
    CompletableFuture<CommandResult> overrideRcAsync(int... channelsPwm);

    /** Releases every RC override. */
    CompletableFuture<CommandResult> releaseRcAsync();

    // ---- missions ---------------------------------------------------------------------------------------

    /** Send wp list: uploads {@code items} as they are (index = seq; ArduPilot treats item 0 as home). */
    CompletableFuture<CommandResult> sendMissionAsync(List<MissionItem> items);

    /** Get wp list: downloads the vehicle's mission (item 0 is ArduPilot's home). */
    CompletableFuture<MissionResult> getMissionAsync();

    /** Completes with SUCCESS when {@code condition} holds on a snapshot, TIMEOUT after {@code timeout}. */
    CompletableFuture<CommandResult> waitUntilAsync(Predicate<Telemetry> condition, Duration timeout, String what);

    // ---- blocking forms ---------------------------------------------------------------------------------

    default CommandResult setParam(String name, double value) {
        return result(setParamAsync(name, value));
    }

    default ParamResult getParam(String name) {
        CompletableFuture<ParamResult> f = getParamAsync(name);
        try {
            return waitFor(f);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return new ParamResult(CommandResult.of(CommandResult.Status.CANCELLED, "interrupted"), name, Double.NaN);
        } catch (ExecutionException e) {
            return new ParamResult(CommandResult.of(CommandResult.Status.FAILED, e.getCause().toString()), name,
                    Double.NaN);
        }
    }

    default CommandResult setMode(CopterMode mode) {
        return result(setModeAsync(mode));
    }

    default CommandResult arm() {
        return result(armAsync());
    }

    default CommandResult disarm() {
        return result(disarmAsync());
    }

    default CommandResult takeOff(double altitudeRelM) {
        return result(takeOffAsync(altitudeRelM));
    }

    default CommandResult setSpeed(double speedMps) {
        return result(setSpeedAsync(speedMps));
    }

    default CommandResult setCurrentWaypoint(int seq) {
        return result(setCurrentWaypointAsync(seq));
    }

    /** Guided goto, blocking until reached. */
    default CommandResult moveTo(double latitudeDeg, double longitudeDeg, double altitudeRelM) {
        return result(moveToAsync(latitudeDeg, longitudeDeg, altitudeRelM, true));
    }

    /** Guided goto; blocks until reached only when {@code untilReached}. */
    default CommandResult moveTo(double latitudeDeg, double longitudeDeg, double altitudeRelM, boolean untilReached) {
        return result(moveToAsync(latitudeDeg, longitudeDeg, altitudeRelM, untilReached));
    }

    default CommandResult moveVelocity(double northMps, double eastMps, double downMps) {
        return result(moveVelocityAsync(northMps, eastMps, downMps));
    }

    default CommandResult clearMission() {
        return result(clearMissionAsync());
    }

    default CommandResult setThrottle(int pwm) {
        return result(setThrottleAsync(pwm));
    }

    default CommandResult overrideRc(int... channelsPwm) {
        return result(overrideRcAsync(channelsPwm));
    }

    default CommandResult releaseRc() {
        return result(releaseRcAsync());
    }

    default CommandResult sendMission(List<MissionItem> items) {
        return result(sendMissionAsync(items));
    }

    default MissionResult getMission() {
        CompletableFuture<MissionResult> f = getMissionAsync();
        try {
            return waitFor(f);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return new MissionResult(CommandResult.of(CommandResult.Status.CANCELLED, "interrupted"), List.of());
        } catch (ExecutionException e) {
            return new MissionResult(CommandResult.of(CommandResult.Status.FAILED, e.getCause().toString()), List.of());
        }
    }

    default CommandResult land() {
        return result(landAsync());
    }

    default CommandResult returnToLaunch() {
        return result(returnToLaunchAsync());
    }

    default CommandResult setHome(double latitudeDeg, double longitudeDeg, double altitudeAmslM) {
        return result(setHomeAsync(latitudeDeg, longitudeDeg, altitudeAmslM));
    }

    default CommandResult setHomeHere() {
        return result(setHomeHereAsync());
    }

    default CommandResult command(int command, float... params) {
        return result(commandAsync(command, params));
    }

    default CommandResult waitUntil(Predicate<Telemetry> condition, Duration timeout, String what) {
        return result(waitUntilAsync(condition, timeout, what));
    }

    /** Blocks until ready to arm or {@code timeout} ({@link #readyToArmAsync(Duration)}). */
    default CommandResult readyToArm(Duration timeout) {
        return result(readyToArmAsync(timeout));
    }

    default CommandResult runPreArmChecks() {
        return result(runPreArmChecksAsync());
    }

    /**
     * Blocks on a result future through {@link #waitFor}; an interruption gives CANCELLED (and keeps the interrupt
     * flag).
     */
    private CommandResult result(CompletableFuture<CommandResult> f) {
        try {
            return waitFor(f);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return CommandResult.of(CommandResult.Status.CANCELLED, "interrupted");
        } catch (ExecutionException e) {
            return CommandResult.of(CommandResult.Status.FAILED, "internal error: " + e.getCause());
        }
    }
}
