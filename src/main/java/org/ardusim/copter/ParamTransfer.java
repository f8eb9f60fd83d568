package org.ardusim.copter;

import java.util.HashMap;
import java.util.Map;
import org.ardusim.link.EventLoop;
import org.ardusim.mavlink.MavParamType;
import org.ardusim.mavlink.messages.ParamRequestRead;
import org.ardusim.mavlink.messages.ParamSet;
import org.ardusim.mavlink.messages.ParamValue;

/**
 * The parameter sub-protocol: a read by name (PARAM_REQUEST_READ with index -1 until the PARAM_VALUE of that name)
 * and a write (PARAM_SET until the PARAM_VALUE echo, FAILED when the vehicle kept another value). A PARAM_SET goes
 * with the parameter's own type once a PARAM_VALUE told it (REAL32 before; ArduPilot converts by its own type).
 * Unknown names get no answer: TIMEOUT after the retries.
 */
final class ParamTransfer extends Transfer {
    private final long timeoutNanos;
    private final int retries;
    private final Map<String, Integer> types = new HashMap<>();

    ParamTransfer(EventLoop loop, Host host, ControllerConfig cfg) {
        super(loop, host);
        this.timeoutNanos = cfg.commandTimeout().toNanos();
        this.retries = cfg.commandRetries();
    }

    Param get(String id) {
        return new Param(id, Float.NaN);
    }

    Param set(String id, float value) {
        return new Param(id, value);
    }

    /** Every PARAM_VALUE (also unrequested ones: they tell a parameter's type). */
    void processParamValue(ParamValue pv) {
        String id = pv.paramId().trim();
        types.put(id, pv.paramType());
        if (running() instanceof Param p && p.id.equals(id)) {
            p.processParamValue(pv.paramValue());
        }
    }

    /** A read ({@code wanted} NaN) or a write of one parameter. */
    final class Param extends WorkItem {
        final String id;
        final float wanted;
        /** The value the vehicle answered, NaN before. */
        double value = Double.NaN;

        Param(String id, float wanted) {
            super((Float.isNaN(wanted) ? "getParam " : "setParam ") + id);
            this.id = id;
            this.wanted = wanted;
        }

        boolean read() {
            return Float.isNaN(wanted);
        }

        @Override
        void start() {
            enter(read() ? ControllerState.PARAM_GET_WAIT_VALUE : ControllerState.PARAM_SET_WAIT_VALUE);
            sendRequest();
            armTimer(this, timeoutNanos);
        }

        private void sendRequest() {
            if (read()) {
                send(new ParamRequestRead(host.targetSystem(), host.targetComponent(), id, -1));
            } else {
                Integer type = types.get(id);
                send(new ParamSet(host.targetSystem(), host.targetComponent(), id, wanted,
                        type == null ? MavParamType.REAL32 : type));
            }
        }

        void processParamValue(float v) {
            value = v;
            if (read() || Math.abs(v - wanted) <= 1e-5f * Math.max(1f, Math.abs(wanted))) {
                finish(CommandResult.success(id + "=" + v));
            } else {
                String why = host.vehicleTexts();
                finish(CommandResult.of(CommandResult.Status.FAILED, "vehicle kept " + id + "=" + v + " (asked "
                        + wanted + ")" + (why == null ? "" : ": " + why)));
            }
        }

        @Override
        void processTimeout() {
            if (!exhausted(retries, "PARAM_VALUE (unknown parameter?)")) {
                sendRequest();
                armTimer(this, timeoutNanos);
            }
        }
    }
}
