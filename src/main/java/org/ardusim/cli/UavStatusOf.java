package org.ardusim.cli;

import org.ardusim.copter.Telemetry;
import org.ardusim.experiment.RealUavRunner;
import org.ardusim.experiment.remote.UavStatus;

/** The status beacon's contents from the real UAV runner's status (the ack fields are the endpoint's). */
final class UavStatusOf {
    private UavStatusOf() {
    }

    static UavStatus status(int id, RealUavRunner.Status s) {
        double nan = Double.NaN;
        if (s.telemetry().isEmpty() || !s.telemetry().get().hasPosition()) {
            String mode = s.telemetry().map(t -> t.mode() == null ? "" : t.mode().name()).orElse("");
            boolean armed = s.telemetry().map(Telemetry::armed).orElse(false);
            return new UavStatus(id, s.state().name(), nan, nan, nan, nan, nan, mode, armed, -1, nan, s.protocol(),
                    s.protocolState(), 0, 0, "");
        }
        Telemetry t = s.telemetry().get();
        return new UavStatus(id, s.state().name(), t.latitudeDeg(), t.longitudeDeg(), t.altitudeRelM(),
                t.headingDeg(), t.groundSpeedMps(), t.mode() == null ? "" : t.mode().name(), t.armed(),
                t.batteryPercent(), t.batteryVoltageV(), s.protocol(), s.protocolState(), 0, 0, "");
    }
}
