package org.ardusim.experiment;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.net.InetAddress;
import java.net.NetworkInterface;
import java.net.SocketException;
import java.net.UnknownHostException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.OptionalInt;
import org.ardusim.experiment.config.ConfigException;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.link.SerialLink;
import org.ardusim.radio.UdpRadioConfig;

/**
 * What the {@code uav} role needs beyond an experiment configuration: the serial port to the flight controller,
 * the UDP broadcast radio, this UAV's id and how it is started.
 *
 * <p>On disk it is the simulator's configuration file (docs/config.md: protocol, missions, output, ...) with one
 * more group, {@code uav}:
 * <pre>{@code
 * { "uav": { "id": 2, "serialPort": "/dev/ttyAMA0", "baud": 57600,
 *            "broadcast": "192.168.1.255", "radioPort": 14650, "startNow": false,
 *            "controlPort": 14651, "controlKey": "a passphrase" },
 *   "protocol": { "name": "mission" }, "missions": { "path": "mission.waypoints" } }
 * }</pre>
 *
 * @param uavId       this UAV's id; empty = derived from the MAC address ({@link #idFromMac})
 * @param serialPort  flight controller's serial port (default /dev/ttyAMA0)
 * @param baud        its baud rate (default 57600)
 * @param broadcast   the WiFi subnet's broadcast address; no default (null until given)
 * @param radioPort   UDP port of the radio (default 14650)
 * @param startNow    start the protocol on its own instead of waiting for the companion's setup and start
 * @param controlPort UDP port of the control channel to the PC companion (default 14651)
 * @param controlKey  passphrase authenticating the control channel; null = the built-in default key
 * @param experiment  protocol, missions, mission options, output folder: the simulator's keys
 */
public record RealUavConfig(OptionalInt uavId, String serialPort, int baud, String broadcast, int radioPort,
        boolean startNow, int controlPort, String controlKey, ExperimentConfig experiment) {

    public static final String GROUP = "uav";

    /** The control channel's default port (the companion's too). */
    public static final int DEFAULT_CONTROL_PORT = 14651;

    /** Defaults: no id (MAC), /dev/ttyAMA0 at 57600, no broadcast address, port 14650, start on command. */
    public static RealUavConfig defaults() {
        return new RealUavConfig(OptionalInt.empty(), SerialLink.DEFAULT_PORT, SerialLink.DEFAULT_BAUD, null,
                UdpRadioConfig.DEFAULT_PORT, false, DEFAULT_CONTROL_PORT, null, ExperimentConfig.defaults());
    }

    /** Reads {@code file}: its {@code uav} group here, everything else as an experiment configuration. */
    public static RealUavConfig load(Path file) throws ConfigException {
        String text;
        try {
            text = Files.readString(file);
        } catch (NoSuchFileException e) {
            throw new ConfigException(file + ": no such file");
        } catch (IOException e) {
            throw new ConfigException(file + ": cannot read: " + e.getMessage());
        }
        JsonObject root;
        try {
            JsonElement e = JsonParser.parseString(text);
            if (!e.isJsonObject()) {
                throw new ConfigException(file + ": a configuration is a JSON object { ... }");
            }
            root = e.getAsJsonObject();
        } catch (JsonParseException e) {
            throw new ConfigException(file + ": malformed JSON: " + e.getMessage());
        }
        JsonElement uav = root.remove(GROUP);
        ExperimentConfig experiment = ExperimentConfig.parse(file.toString(), root.toString());
        RealUavConfig c = defaults().withExperiment(experiment);
        if (uav == null || uav.isJsonNull()) {
            return c;
        }
        if (!uav.isJsonObject()) {
            throw new ConfigException(file + ": uav must be an object { ... }");
        }
        List<String> problems = new ArrayList<>();
        for (var m : uav.getAsJsonObject().entrySet()) {
            JsonElement v = m.getValue();
            try {
                c = switch (m.getKey()) {
                    case "id" -> c.withUavId(v.getAsString());
                    case "serialPort" -> c.withSerialPort(v.getAsString());
                    case "baud" -> c.withBaud(v.getAsString());
                    case "broadcast" -> c.withBroadcast(v.getAsString());
                    case "radioPort" -> c.withRadioPort(v.getAsString());
                    case "startNow" -> c.withStartNow(v.getAsBoolean());
                    case "controlPort" -> c.withControlPort(v.getAsString());
                    case "controlKey" -> c.withControlKey(v.getAsString());
                    default -> throw new IllegalArgumentException("unknown key uav." + m.getKey()
                            + " (known: id, serialPort, baud, broadcast, radioPort, startNow, controlPort, controlKey)");
                };
            } catch (IllegalArgumentException | IllegalStateException | UnsupportedOperationException e) {
                problems.add(file + ": " + e.getMessage());
            }
        }
        if (!problems.isEmpty()) {
            throw new ConfigException(problems);
        }
        return c;
    }

    public RealUavConfig withExperiment(ExperimentConfig e) {
        return new RealUavConfig(uavId, serialPort, baud, broadcast, radioPort, startNow, controlPort, controlKey,
                e);
    }

    /** Every field but the passphrase (never logged). */
    @Override
    public String toString() {
        return "RealUavConfig[uavId=" + uavId + ", serialPort=" + serialPort + ", baud=" + baud + ", broadcast="
                + broadcast + ", radioPort=" + radioPort + ", startNow=" + startNow + ", controlPort=" + controlPort
                + ", controlKey=" + (controlKey == null ? "default" : "(set)") + "]";
    }

    /** A UAV id: an integer 0..65535, or "mac" for the MAC-derived one. */
    public RealUavConfig withUavId(String text) {
        if (text.isBlank() || text.strip().equalsIgnoreCase("mac")) {
            return new RealUavConfig(OptionalInt.empty(), serialPort, baud, broadcast, radioPort, startNow,
                    controlPort, controlKey, experiment);
        }
        int id = integer("UAV id", text, 0, 65_535);
        return new RealUavConfig(OptionalInt.of(id), serialPort, baud, broadcast, radioPort, startNow,
                controlPort, controlKey, experiment);
    }

    public RealUavConfig withSerialPort(String port) {
        if (port == null || port.isBlank()) {
            throw new IllegalArgumentException("serial port is empty (e.g. /dev/ttyAMA0)");
        }
        return new RealUavConfig(uavId, port.strip(), baud, broadcast, radioPort, startNow, controlPort, controlKey,
                experiment);
    }

    public RealUavConfig withBaud(String text) {
        return new RealUavConfig(uavId, serialPort, integer("baud rate", text, 1200, 4_000_000), broadcast, radioPort,
                startNow, controlPort, controlKey, experiment);
    }

    public RealUavConfig withBroadcast(String address) {
        return new RealUavConfig(uavId, serialPort, baud, address == null || address.isBlank() ? null : address.strip(),
                radioPort, startNow, controlPort, controlKey, experiment);
    }

    public RealUavConfig withRadioPort(String text) {
        return new RealUavConfig(uavId, serialPort, baud, broadcast, integer("radio port", text, 1, 65_535),
                startNow, controlPort, controlKey, experiment);
    }

    public RealUavConfig withStartNow(boolean now) {
        return new RealUavConfig(uavId, serialPort, baud, broadcast, radioPort, now, controlPort, controlKey,
                experiment);
    }

    public RealUavConfig withControlPort(String text) {
        return new RealUavConfig(uavId, serialPort, baud, broadcast, radioPort, startNow,
                integer("control port", text, 1, 65_535), controlKey, experiment);
    }

    /** The control channel's passphrase; blank = the built-in default key. */
    public RealUavConfig withControlKey(String passphrase) {
        return new RealUavConfig(uavId, serialPort, baud, broadcast, radioPort, startNow, controlPort,
                passphrase == null || passphrase.isBlank() ? null : passphrase, experiment);
    }

    private static int integer(String what, String text, int min, int max) {
        int v;
        try {
            v = Integer.parseInt(text.strip());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " must be an integer " + min + ".." + max + ", got '" + text
                    + "'");
        }
        if (v < min || v > max) {
            throw new IllegalArgumentException(what + " must be " + min + ".." + max + ", got " + v);
        }
        return v;
    }

    /** The one-line message when the broadcast address is missing (the radio never guesses one). */
    public static final String BROADCAST_MISSING = "radio broadcast address missing: set --broadcast to your WiFi "
            + "subnet's broadcast address, e.g. 192.168.1.255";

    /** The broadcast address, resolved without any DNS lookup; a one-line problem when missing or not an IP. */
    public InetAddress broadcastAddress() {
        if (broadcast == null) {
            throw new IllegalArgumentException(BROADCAST_MISSING);
        }
        if (!broadcast.matches("[0-9]{1,3}(\\.[0-9]{1,3}){3}")) {
            throw new IllegalArgumentException("radio broadcast address '" + broadcast
                    + "' is not an IPv4 address like 192.168.1.255");
        }
        try {
            return InetAddress.getByName(broadcast);   // a literal: no lookup
        } catch (UnknownHostException e) {
            throw new IllegalArgumentException("radio broadcast address '" + broadcast + "' is not valid");
        }
    }

    /** The configured id, else the MAC-derived one. */
    public int resolvedUavId() {
        if (uavId.isPresent()) {
            return uavId.getAsInt();
        }
        return idFromMac().orElseThrow(() -> new IllegalArgumentException("UAV id missing and no network interface "
                + "with a MAC address is up: set --uav-id N"));
    }

    /**
     * The id derived from the MAC address of the active interface: among the interfaces that are up, not loopback,
     * not virtual and have a 6-byte hardware address, the one with the smallest name (wlan0 before wlan1; eth0
     * before wlan0), and of its MAC the last byte (0..255). Two UAVs whose MACs end in the same byte collide:
     * set {@code uav.id} explicitly then.
     */
    public static OptionalInt idFromMac() {
        List<NetworkInterface> up = new ArrayList<>();
        try {
            for (NetworkInterface n : Collections.list(NetworkInterface.getNetworkInterfaces())) {
                byte[] mac = n.getHardwareAddress();
                if (n.isUp() && !n.isLoopback() && !n.isVirtual() && mac != null && mac.length == 6) {
                    up.add(n);
                }
            }
        } catch (SocketException e) {
            return OptionalInt.empty();
        }
        up.sort((a, b) -> a.getName().compareTo(b.getName()));
        for (NetworkInterface n : up) {
            try {
                byte[] mac = n.getHardwareAddress();
                return OptionalInt.of(idFromMac(mac));
            } catch (SocketException e) {
                // went down meanwhile: next
            }
        }
        return OptionalInt.empty();
    }

    /** The last byte of a MAC address, 0..255. */
    public static int idFromMac(byte[] mac) {
        return mac[mac.length - 1] & 0xff;
    }
}
