package org.ardusim.protocol;

import com.google.gson.JsonObject;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;
import org.ardusim.mavlink.CopterMode;

/**
 * A user's protocol, found only through src/test/resources/META-INF/services: a setup step takes every UAV off
 * to {@code altitudeM} in GUIDED; then each UAV broadcasts its id until every UAV has heard every other, and lands.
 * Finished when every UAV has landed and disarmed.
 */
public final class EchoTestProtocol implements Protocol {
    public static final String NAME = "test-echo";
    private double altitudeM = 5;
    private final AtomicInteger done = new AtomicInteger();
    private final Set<String> heard = ConcurrentHashMap.newKeySet();
    private int uavCount;

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public void configure(JsonObject options) {
        for (String k : options.keySet()) {
            if (!k.equals("altitudeM")) {
                throw new IllegalArgumentException("unknown option " + k + " (known: altitudeM)");
            }
        }
        if (options.has("altitudeM")) {
            altitudeM = options.get("altitudeM").getAsDouble();
            if (!(altitudeM >= 2 && altitudeM <= 100)) {
                throw new IllegalArgumentException("altitudeM must be 2..100, got " + altitudeM);
            }
        }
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
        var c = uav.copter();
        for (var step : java.util.List.<java.util.function.Supplier<org.ardusim.copter.CommandResult>>of(
                () -> c.setMode(CopterMode.GUIDED), c::arm, () -> c.takeOff(altitudeM))) {
            var r = step.get();
            if (!r.ok()) {
                throw new IllegalStateException("UAV " + uav.uavId() + " could not take off: " + r);
            }
        }
    }

    @Override
    public void start(UavContext uav) {
        Set<Integer> others = ConcurrentHashMap.newKeySet();
        uav.startThread("listener", () -> {
            try {
                while (others.size() < uav.uavCount() - 1) {
                    byte[] m = uav.radio().receive();
                    int from = Integer.parseInt(new String(m, StandardCharsets.UTF_8));
                    others.add(from);
                    heard.add(uav.uavId() + "<-" + from);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
        uav.startThread("talker", () -> {
            try {
                int pairs = uav.uavCount() * (uav.uavCount() - 1);
                while (heard.size() < pairs) {   // until every UAV has heard every other
                    uav.radio().send(String.valueOf(uav.uavId()).getBytes(StandardCharsets.UTF_8));
                    uav.clock().sleep(Duration.ofMillis(500));
                }
                if (uav.copter().land().ok()
                        && uav.copter().waitUntil(t -> !t.armed(), Duration.ofMinutes(2), "disarmed").ok()) {
                    done.incrementAndGet();
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
    }

    @Override
    public boolean isFinished() {
        return uavCount > 0 && done.get() == uavCount;
    }

    @Override
    public String resultsText() {
        return "heard " + heard.size() + " pairs";
    }

    @Override
    public void writeResults(Path folder) throws IOException {
        Files.writeString(folder.resolve("echo.txt"), String.join("\n", new java.util.TreeSet<>(heard)));
    }
}
