package org.ardusim.bench;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.annotations.MavlinkMessageInfo;
import io.dronefleet.mavlink.common.CommonDialect;
import io.dronefleet.mavlink.common.MavCmd;
import io.dronefleet.mavlink.protocol.MavlinkPacket;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadDeserializer;
import io.dronefleet.mavlink.serialization.payload.reflection.ReflectionPayloadSerializer;
import io.dronefleet.mavlink.util.EnumValue;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.concurrent.TimeUnit;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkFrame;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.GlobalPositionInt;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.infra.Blackhole;

/**
 * Encodes and decodes one MAVLink 2 frame per operation, with our codec and with dronefleet 1.1.11 (the
 * reflection-based Java library), for the two messages ArduSim sends most: GLOBAL_POSITION_INT (telemetry,
 * every UAV several times a second) and COMMAND_LONG (commands). Both libraries start from a prepared message
 * object and end with a whole frame (encode), or start from a frame's bytes and end with a message object
 * (decode), checksum checked. dronefleet is measured twice: through {@link MavlinkConnection} over streams (what
 * an application uses) and through its packet and reflection serializer classes alone (its floor).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class MavlinkCodecBenchmark {
    @Param({"GLOBAL_POSITION_INT", "COMMAND_LONG"})
    public String message;

    private static final ReflectionPayloadSerializer SERIALIZER = new ReflectionPayloadSerializer();
    private static final ReflectionPayloadDeserializer DESERIALIZER = new ReflectionPayloadDeserializer();

    // ours
    private MavlinkMessage ours;
    private final MavlinkEncoder encoder = new MavlinkEncoder(1, 1);
    private final byte[] out = new byte[MavlinkFrame.MAX_FRAME_LENGTH];
    private byte[] frame;
    private MavlinkParser decodingParser;
    private MavlinkParser framingParser;
    private int lastSeq;

    // dronefleet
    private Object theirs;
    private Class<?> theirClass;
    private MavlinkMessageInfo theirInfo;
    private MavlinkConnection sendingConnection;
    private MavlinkConnection receivingConnection;

    @Setup
    public void setUp(Blackhole bh) {
        ours = sample(message);
        theirs = dronefleetOf(ours);
        theirClass = theirs.getClass();
        theirInfo = theirClass.getAnnotation(MavlinkMessageInfo.class);
        // both libraries decode this same frame (ours, truncated as MAVLink 2 requires; dronefleet reads it too)
        frame = MavlinkEncoder.toBytes(ours, 0, 1, 1);
        // the handler hands each decoded record to JMH's blackhole, as dronefleet's decoded objects are
        decodingParser = new MavlinkParser(f -> {
            if (f.msgId() == GlobalPositionInt.ID) {
                bh.consume(GlobalPositionInt.decode(f.reader()));
            } else if (f.msgId() == CommandLong.ID) {
                bh.consume(CommandLong.decode(f.reader()));
            }
        });
        framingParser = new MavlinkParser(f -> lastSeq = f.seq());
        sendingConnection = MavlinkConnection.builder(InputStream.nullInputStream(), new DiscardingOutputStream())
                .defaultDialect(new CommonDialect()).build();
        receivingConnection = MavlinkConnection.builder(new RepeatingInputStream(frame), OutputStream.nullOutputStream())
                .defaultDialect(new CommonDialect()).build();
    }

    /** The message every measurement encodes and decodes: realistic values, nothing truncated but trailing zeros. */
    static MavlinkMessage sample(String name) {
        return switch (name) {
            case "GLOBAL_POSITION_INT" -> new GlobalPositionInt(1_234_567L, 394_820_000, -3_460_000, 35_000, 20_000,
                    -150, -230, 12, 27_000);
            case "COMMAND_LONG" -> new CommandLong(1, 1, org.ardusim.mavlink.MavCmd.NAV_WAYPOINT, 0, 0f, 2f, 0f,
                    Float.NaN, 39.482f, -0.346f, 30f);
            default -> throw new IllegalArgumentException(name);
        };
    }

    /** The same message as a dronefleet object. */
    static Object dronefleetOf(MavlinkMessage m) {
        if (m instanceof GlobalPositionInt g) {
            return io.dronefleet.mavlink.common.GlobalPositionInt.builder()
                    .timeBootMs(g.timeBootMs()).lat(g.lat()).lon(g.lon()).alt(g.alt())
                    .relativeAlt(g.relativeAlt()).vx(g.vx()).vy(g.vy()).vz(g.vz()).hdg(g.hdg()).build();
        }
        CommandLong c = (CommandLong) m;
        return io.dronefleet.mavlink.common.CommandLong.builder()
                .targetSystem(c.targetSystem()).targetComponent(c.targetComponent())
                .command(EnumValue.<MavCmd>create(c.command())).confirmation(c.confirmation())
                .param1(c.param1()).param2(c.param2()).param3(c.param3()).param4(c.param4())
                .param5(c.param5()).param6(c.param6()).param7(c.param7()).build();
    }

    /** Ours: message → MAVLink 2 frame in a reused buffer. */
    @Benchmark
    public int oursEncode() {
        return encoder.encode(ours, false, out, 0);
    }

    /** Ours: frame bytes → parser (framing, checksum) → decoded record. */
    @Benchmark
    public void oursDecode() {
        decodingParser.feed(frame, 0, frame.length);
    }

    /** Ours: frame bytes → parser (framing, checksum) → frame delivered, payload not decoded. */
    @Benchmark
    public int oursParseOnly() {
        framingParser.feed(frame, 0, frame.length);
        return lastSeq;
    }

    /** dronefleet: {@code MavlinkConnection.send2} onto a stream that discards the bytes. */
    @Benchmark
    public void dronefleetEncode() throws IOException {
        sendingConnection.send2(1, 1, theirs);
    }

    /** dronefleet: {@code MavlinkConnection.next()} from a stream repeating the frame. */
    @Benchmark
    public Object dronefleetDecode() throws IOException {
        return receivingConnection.next().getPayload();
    }

    /** dronefleet without the connection: reflection serializer, then its packet class. */
    @Benchmark
    public byte[] dronefleetPacketEncode() {
        byte[] payload = SERIALIZER.serialize(theirs);
        return MavlinkPacket.createUnsignedMavlink2Packet(0, 1, 1, theirInfo.id(), theirInfo.crc(), payload)
                .getRawBytes();
    }

    /** dronefleet without the connection: its packet class (checksum checked), then the reflection deserializer. */
    @Benchmark
    public Object dronefleetPacketDecode() {
        MavlinkPacket p = MavlinkPacket.fromV2Bytes(frame);
        if (!p.validateCrc(theirInfo.crc())) {
            throw new IllegalStateException("bad CRC");
        }
        return DESERIALIZER.deserialize(p.getPayload(), theirClass);
    }

    /** Bytes go nowhere (dronefleet's sending side). */
    static final class DiscardingOutputStream extends OutputStream {
        long count;

        @Override
        public void write(int b) {
            count++;
        }

        @Override
        public void write(byte[] b, int off, int len) {
            count += len;
        }
    }

    /** The same frame over and over (dronefleet's receiving side). */
    static final class RepeatingInputStream extends InputStream {
        private final byte[] data;
        private int pos;

        RepeatingInputStream(byte[] data) {
            this.data = data;
        }

        @Override
        public int read() {
            int b = data[pos] & 0xFF;
            pos = pos + 1 == data.length ? 0 : pos + 1;
            return b;
        }

        @Override
        public int read(byte[] b, int off, int len) {
            int n = Math.min(len, data.length - pos);
            System.arraycopy(data, pos, b, off, n);
            pos = pos + n == data.length ? 0 : pos + n;
            return n;
        }

        @Override
        public int available() {
            return data.length - pos;
        }
    }
}
