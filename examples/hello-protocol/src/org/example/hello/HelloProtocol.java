package org.example.hello;

import com.google.gson.JsonObject;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Copter;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.protocol.Clock;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.Protocol;
import org.ardusim.protocol.ProtocolOptions;
import org.ardusim.protocol.UavContext;

/**
 * A protocol in a jar of its own (see README.md beside it): every UAV takes off to {@code altitudeM}, says hello
 * by radio every {@code periodS} with its id, and lands once it has heard every other UAV. It keeps what it knows per
 * UAV and shares nothing between UAVs but radio frames, so the same class runs on real multicopters.
 */
public final class HelloProtocol implements Protocol {
    private double altitudeM;
    private Duration period;
    private int uavCount;
    /** Per UAV this instance runs (all of them in the simulator, one on a real multicopter). */
    private final Map<Integer, Uav> uavs = new ConcurrentHashMap<>();

    /** What one UAV knows: whom it has heard, and when for the first time (experiment seconds). */
    private static final class Uav {
        final Map<Integer, Double> heard = new ConcurrentHashMap<>();
        volatile String state = "waiting";
        volatile String failure;
    }

    @Override
    public String name() {
        return "hello";
    }

    @Override
    public void configure(JsonObject options) {
        ProtocolOptions o = new ProtocolOptions(options, Set.of("altitudeM", "periodS"));
        altitudeM = o.number("altitudeM", 5, 2, 100);
        period = Duration.ofMillis(Math.round(1000 * o.number("periodS", 1, 0.1, 60)));
    }

    @Override
    public void initialize(ExperimentInfo info) {
        uavCount = info.uavCount();
    }

    @Override
    public boolean hasSetup() {
        return true;
    }

    @Override
    public void setup(UavContext uav) {
        Uav me = uavs.computeIfAbsent(uav.uavId(), id -> new Uav());
        Copter c = uav.copter();
        CommandResult r = c.setMode(CopterMode.GUIDED);
        r = r.ok() ? c.arm() : r;
        r = r.ok() ? c.takeOff(altitudeM) : r;
        if (!r.ok()) {
            throw new IllegalStateException("UAV " + uav.uavId() + " could not take off: " + r);
        }
        me.state = "flying";
    }

    @Override
    public void start(UavContext uav) {
        Uav me = uavs.computeIfAbsent(uav.uavId(), id -> new Uav());
        uav.startThread("listener", () -> {
            try {
                while (me.heard.size() < uav.uavCount() - 1) {
                    byte[] frame = uav.radio().receive();
                    if (frame.length == Integer.BYTES) {
                        me.heard.putIfAbsent(ByteBuffer.wrap(frame).getInt(), uav.clock().nowS());
                    }
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();   // the experiment ends: stop
            }
        });
        uav.startThread("talker", () -> {
            try {
                byte[] hello = ByteBuffer.allocate(Integer.BYTES).putInt(uav.uavId()).array();
                // a phase of its own, so that UAVs starting together do not send together forever
                uav.clock().sleep(Duration.ofNanos(Clock.phaseNanos(uav.uavId(), period.toNanos())));
                while (me.heard.size() < uav.uavCount() - 1) {
                    uav.radio().send(hello);
                    uav.clock().sleep(period);
                }
                uav.radio().send(hello);   // once more: the others may not have heard this UAV yet
                me.state = "landing";
                CommandResult r = uav.copter().land();
                r = r.ok() ? uav.copter().waitUntil(t -> !t.armed(), Duration.ofMinutes(2), "disarmed") : r;
                if (!r.ok()) {
                    me.failure = "UAV " + uav.uavId() + " did not land: " + r;
                }
                me.state = r.ok() ? "landed" : "failed";
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
    }

    @Override
    public boolean isFinished() {
        return !uavs.isEmpty() && uavs.values().stream().allMatch(u -> u.state.equals("landed")
                || u.state.equals("failed"));
    }

    @Override
    public Optional<String> failure() {
        return uavs.values().stream().map(u -> u.failure).filter(f -> f != null).findFirst();
    }

    @Override
    public String uavState(int uavId) {
        Uav u = uavs.get(uavId);
        return u == null ? "" : u.state + ", heard " + u.heard.size();
    }

    @Override
    public String resultsText() {
        long all = uavs.values().stream().filter(u -> u.heard.size() == uavCount - 1).count();
        return all + " of " + uavs.size() + " UAVs heard every other UAV";
    }

    /** hello.csv: when each UAV first heard each other one. */
    @Override
    public void writeResults(Path folder) throws IOException {
        StringBuilder csv = new StringBuilder("uav,heard_uav,first_heard_s\n");
        for (var u : new TreeMap<>(uavs).entrySet()) {
            for (var h : new TreeMap<>(u.getValue().heard).entrySet()) {
                csv.append(u.getKey()).append(',').append(h.getKey()).append(',')
                        .append(String.format(java.util.Locale.ROOT, "%.3f", h.getValue())).append('\n');
            }
        }
        Files.writeString(folder.resolve("hello.csv"), csv);
    }
}
