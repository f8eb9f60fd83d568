package org.ardusim.experiment.remote;

import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import org.ardusim.experiment.Swarm;

/**
 * The control channel's datagrams, byte by byte. Every number is big-endian.
 *
 * <pre>
 * offset size  field
 * 0      1     magic 0xA5
 * 1      1     magic 0x43 ('C', control)
 * 2      1     version, 1
 * 3      1     type: 1 STATUS (UAV → companion), 2 COMMAND (companion → UAV)
 * 4      …     body (below)
 * end-16 16    MAC: HMAC-SHA256 with the {@link ControlKey} over every byte before it, first 16 bytes
 * </pre>
 *
 * <p>COMMAND body:
 * <pre>
 * int64  session   the companion's session, random, non-zero (a restarted companion has a new one)
 * int64  seq       the command's number in that session, 1, 2, 3, … (resends repeat it)
 * int32  target    the UAV id it is for, -1 for all
 * u8     command   {@link ControlCommand} ordinal (0 SETUP, 1 START, 2 LAND, 3 RTL, 4 RECOVER_CONTROL)
 * u16    count     swarm members: at least 1 for SETUP, 0 for every other command
 * count × { int32 id, int32 latDegE7, int32 lonDegE7 }   the swarm SETUP names, in any order
 * </pre>
 *
 * <p>STATUS body, the {@link UavStatus} fields in their order:
 * <pre>
 * int32   uavId
 * string  state
 * int32   latDegE7
 * int32   lonDegE7
 * float32 altRelM
 * float32 headingDeg
 * float32 speedMps
 * string  mode
 * u8      armed (0 or 1)
 * float32 batteryPercent
 * float32 batteryVolts
 * string  protocol
 * string  protocolState
 * int64   ackSession
 * int64   ackSeq
 * string  ackText
 * </pre>
 *
 * <p>A string is a u8 byte count (at most {@link #MAX_STRING_BYTES}) and that many bytes of UTF-8; longer strings
 * are cut when sent, at a character boundary. Positions are degrees × 10<sup>7</sup> rounded; an unknown (NaN) or
 * impossible (beyond ±180°) position is sent as {@link #NO_POSITION} and read back as NaN. Floats are IEEE 754
 * single precision, so NaN (unknown altitude, battery voltage, …) survives as it is.
 *
 * <p>{@link #decode} refuses (returns empty) anything not exactly this: too short, wrong magic, version or type,
 * a wrong MAC, a string, count or total length that does not add up, bytes left over, a command ordinal out of
 * range, a SETUP without members or with an id twice, a session of 0 or a sequence number below 1, a target below
 * -1, invalid UTF-8. It never throws.
 */
final class ControlWire {
    static final byte MAGIC_0 = (byte) 0xA5;
    static final byte MAGIC_1 = 0x43;
    static final byte VERSION = 1;
    static final byte TYPE_STATUS = 1;
    static final byte TYPE_COMMAND = 2;
    static final int HEADER_BYTES = 4;
    /** Longest string on the wire, in UTF-8 bytes. */
    static final int MAX_STRING_BYTES = 64;
    /** Target of a command to every UAV. */
    static final int TO_ALL = -1;
    /** The degE7 value of an unknown position. */
    static final int NO_POSITION = Integer.MIN_VALUE;
    /** Most swarm members a SETUP carries: keeps the datagram under the 65 507 bytes UDP allows. */
    static final int MAX_MEMBERS = 5_000;

    private static final int MEMBER_BYTES = 12;

    private ControlWire() {
    }

    /** A decoded datagram. */
    sealed interface Message permits StatusMessage, CommandMessage {
    }

    /** A UAV's status beacon. */
    record StatusMessage(UavStatus status) implements Message {
    }

    /**
     * A companion's command.
     *
     * @param swarm the swarm, present exactly for SETUP
     */
    record CommandMessage(long session, long seq, int target, ControlCommand command, Optional<Swarm> swarm)
            implements Message {
        CommandMessage {
            if (swarm.isPresent() != (command == ControlCommand.SETUP)) {
                throw new IllegalArgumentException("SETUP and only SETUP names a swarm, got " + command
                        + (swarm.isPresent() ? " with" : " without") + " one");
            }
        }
    }

    /** The STATUS datagram of {@code s}, with its MAC. */
    static byte[] encodeStatus(UavStatus s, ControlKey key) {
        ByteBuffer b = ByteBuffer.allocate(HEADER_BYTES + 4 + 4 + 4 + 3 * 4 + 1 + 2 * 4 + 2 * 8
                + 5 * (1 + MAX_STRING_BYTES) + ControlKey.MAC_BYTES);
        header(b, TYPE_STATUS);
        b.putInt(s.uavId());
        putString(b, s.state());
        b.putInt(toDegE7(s.latDeg()));
        b.putInt(toDegE7(s.lonDeg()));
        b.putFloat((float) s.altRelM());
        b.putFloat((float) s.headingDeg());
        b.putFloat((float) s.speedMps());
        putString(b, s.mode());
        b.put((byte) (s.armed() ? 1 : 0));
        b.putFloat((float) s.batteryPercent());
        b.putFloat((float) s.batteryVolts());
        putString(b, s.protocol());
        putString(b, s.protocolState());
        b.putLong(s.ackSession());
        b.putLong(s.ackSeq());
        putString(b, s.ackText());
        return seal(b, key);
    }

    /** The COMMAND datagram of {@code c}, with its MAC. */
    static byte[] encodeCommand(CommandMessage c, ControlKey key) {
        List<Swarm.Member> members = c.swarm().map(Swarm::members).orElse(List.of());
        if (members.size() > MAX_MEMBERS) {
            throw new IllegalArgumentException("a SETUP names at most " + MAX_MEMBERS + " UAVs, got "
                    + members.size());
        }
        ByteBuffer b = ByteBuffer.allocate(HEADER_BYTES + 8 + 8 + 4 + 1 + 2 + MEMBER_BYTES * members.size()
                + ControlKey.MAC_BYTES);
        header(b, TYPE_COMMAND);
        b.putLong(c.session());
        b.putLong(c.seq());
        b.putInt(c.target());
        b.put((byte) c.command().ordinal());
        b.putShort((short) members.size());
        for (Swarm.Member m : members) {
            b.putInt(m.id());
            b.putInt(toDegE7(m.latDeg()));
            b.putInt(toDegE7(m.lonDeg()));
        }
        return seal(b, key);
    }

    /** The message in {@code datagram} (exactly the bytes received), or empty when it is not a valid one. */
    static Optional<Message> decode(byte[] datagram, ControlKey key) {
        int n = datagram.length;
        if (n < HEADER_BYTES + ControlKey.MAC_BYTES || datagram[0] != MAGIC_0 || datagram[1] != MAGIC_1
                || datagram[2] != VERSION || (datagram[3] != TYPE_STATUS && datagram[3] != TYPE_COMMAND)
                || !key.verify(datagram, n)) {
            return Optional.empty();
        }
        ByteBuffer b = ByteBuffer.wrap(datagram, HEADER_BYTES, n - HEADER_BYTES - ControlKey.MAC_BYTES);
        try {
            Optional<Message> m = datagram[3] == TYPE_STATUS ? decodeStatus(b) : decodeCommand(b);
            return b.hasRemaining() ? Optional.empty() : m;
        } catch (BufferUnderflowException | CharacterCodingException | IllegalArgumentException e) {
            return Optional.empty();
        }
    }

    private static Optional<Message> decodeStatus(ByteBuffer b) throws CharacterCodingException {
        int uavId = b.getInt();
        String state = getString(b);
        double lat = fromDegE7(b.getInt());
        double lon = fromDegE7(b.getInt());
        double alt = b.getFloat();
        double heading = b.getFloat();
        double speed = b.getFloat();
        String mode = getString(b);
        byte armed = b.get();
        if (armed != 0 && armed != 1) {
            return Optional.empty();
        }
        double batteryPercent = b.getFloat();
        double batteryVolts = b.getFloat();
        String protocol = getString(b);
        String protocolState = getString(b);
        long ackSession = b.getLong();
        long ackSeq = b.getLong();
        String ackText = getString(b);
        return Optional.of(new StatusMessage(new UavStatus(uavId, state, lat, lon, alt, heading, speed, mode,
                armed == 1, batteryPercent, batteryVolts, protocol, protocolState, ackSession, ackSeq, ackText)));
    }

    private static Optional<Message> decodeCommand(ByteBuffer b) {
        long session = b.getLong();
        long seq = b.getLong();
        int target = b.getInt();
        int ordinal = Byte.toUnsignedInt(b.get());
        int count = Short.toUnsignedInt(b.getShort());
        ControlCommand[] commands = ControlCommand.values();
        if (session == 0 || seq < 1 || target < TO_ALL || ordinal >= commands.length
                || b.remaining() != count * MEMBER_BYTES) {
            return Optional.empty();
        }
        ControlCommand command = commands[ordinal];
        if ((command == ControlCommand.SETUP) != (count > 0)) {
            return Optional.empty();
        }
        List<Swarm.Member> members = new ArrayList<>(count);
        for (int i = 0; i < count; i++) {
            members.add(new Swarm.Member(b.getInt(), fromDegE7(b.getInt()), fromDegE7(b.getInt())));
        }
        // Swarm refuses an id twice (IllegalArgumentException, caught by decode)
        Optional<Swarm> swarm = count > 0 ? Optional.of(new Swarm(members)) : Optional.empty();
        return Optional.of(new CommandMessage(session, seq, target, command, swarm));
    }

    /** {@code s} (null as empty) in UTF-8, cut to at most {@link #MAX_STRING_BYTES} at a character boundary. */
    static byte[] utf8Truncated(String s) {
        byte[] bytes = (s == null ? "" : s).getBytes(StandardCharsets.UTF_8);
        if (bytes.length <= MAX_STRING_BYTES) {
            return bytes;
        }
        int end = MAX_STRING_BYTES;
        // bytes[end] is the first one left out: while it continues a character (10xxxxxx), that character goes too
        while (end > 0 && (bytes[end] & 0xC0) == 0x80) {
            end--;
        }
        return Arrays.copyOf(bytes, end);
    }

    static int toDegE7(double deg) {
        return Math.abs(deg) <= 180 ? (int) Math.round(deg * 1e7) : NO_POSITION;
    }

    static double fromDegE7(int degE7) {
        return degE7 == NO_POSITION ? Double.NaN : degE7 / 1e7;
    }

    private static void header(ByteBuffer b, byte type) {
        b.put(MAGIC_0).put(MAGIC_1).put(VERSION).put(type);
    }

    private static byte[] seal(ByteBuffer b, ControlKey key) {
        int bodyEnd = b.position();
        byte[] out = Arrays.copyOf(b.array(), bodyEnd + ControlKey.MAC_BYTES);
        System.arraycopy(key.mac(out, 0, bodyEnd), 0, out, bodyEnd, ControlKey.MAC_BYTES);
        return out;
    }

    private static void putString(ByteBuffer b, String s) {
        byte[] bytes = utf8Truncated(s);
        b.put((byte) bytes.length);
        b.put(bytes);
    }

    private static String getString(ByteBuffer b) throws CharacterCodingException {
        int n = Byte.toUnsignedInt(b.get());
        if (n > MAX_STRING_BYTES) {
            throw new IllegalArgumentException("string of " + n + " bytes");
        }
        byte[] bytes = new byte[n];
        b.get(bytes);
        CharBuffer chars = StandardCharsets.UTF_8.newDecoder().decode(ByteBuffer.wrap(bytes));
        return chars.toString();
    }
}
