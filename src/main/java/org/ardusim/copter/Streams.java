package org.ardusim.copter;

import java.util.List;
import org.ardusim.mavlink.MavDataStream;
import org.ardusim.mavlink.messages.BatteryStatus;
import org.ardusim.mavlink.messages.EkfStatusReport;
import org.ardusim.mavlink.messages.ExtendedSysState;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.ardusim.mavlink.messages.GpsRawInt;
import org.ardusim.mavlink.messages.MissionCurrent;
import org.ardusim.mavlink.messages.RequestDataStream;
import org.ardusim.mavlink.messages.SysStatus;

/**
 * The telemetry a Controller asks for: one SET_MESSAGE_INTERVAL per message, and the REQUEST_DATA_STREAM groups
 * that carry the same messages on a vehicle that does not know SET_MESSAGE_INTERVAL.
 */
final class Streams {
    /**
     * One message at one interval.
     *
     * @param readinessSource the {@link Readiness} source it feeds (0 none): not required when refused
     */
    record Wanted(int msgId, int intervalUs, int readinessSource) {
    }

    private Streams() {
    }

    /** Position at {@code positionIntervalMs}, the rest at 1 Hz. */
    static List<Wanted> wanted(int positionIntervalMs) {
        int second = 1_000_000;
        return List.of(new Wanted(GlobalPositionInt.ID, positionIntervalMs * 1000, 0),
                new Wanted(SysStatus.ID, second, Readiness.SYS_STATUS), new Wanted(BatteryStatus.ID, second, 0),
                new Wanted(ExtendedSysState.ID, second, 0), new Wanted(MissionCurrent.ID, second, 0),
                new Wanted(GpsRawInt.ID, second, Readiness.GPS), new Wanted(EkfStatusReport.ID, second, Readiness.EKF));
    }

    /** POSITION at the position rate, EXTENDED_STATUS, EXTRA1 and EXTRA3 at 1 Hz. */
    static List<RequestDataStream> fallback(int targetSys, int targetComp, int positionIntervalMs) {
        int posHz = Math.max(1, 1000 / Math.max(1, positionIntervalMs));
        return List.of(new RequestDataStream(targetSys, targetComp, MavDataStream.POSITION, posHz, 1),
                new RequestDataStream(targetSys, targetComp, MavDataStream.EXTENDED_STATUS, 1, 1),
                new RequestDataStream(targetSys, targetComp, MavDataStream.EXTRA1, 1, 1),
                new RequestDataStream(targetSys, targetComp, MavDataStream.EXTRA3, 1, 1));
    }
}
