package org.ardusim.mavlink.messages;

import java.util.Arrays;
import org.ardusim.mavlink.FieldType;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** AUTOPILOT_VERSION (148): the autopilot's capabilities and software, middleware, OS and board versions. */
public record AutopilotVersion(long capabilities, long flightSwVersion, long middlewareSwVersion,
                               long osSwVersion, long boardVersion, byte[] flightCustomVersion,
                               byte[] middlewareCustomVersion, byte[] osCustomVersion, int vendorId,
                               int productId, long uid, byte[] uid2)
        implements MavlinkMessage {
    public static final int ID = 148;
    public static final MessageDef DEF = MessageDef.builder(ID, "AUTOPILOT_VERSION")
            .u64("capabilities").u32("flight_sw_version").u32("middleware_sw_version").u32("os_sw_version")
            .u32("board_version").array("flight_custom_version", FieldType.UINT8, 8)
            .array("middleware_custom_version", FieldType.UINT8, 8)
            .array("os_custom_version", FieldType.UINT8, 8).u16("vendor_id").u16("product_id").u64("uid")
            .extensions().array("uid2", FieldType.UINT8, 18)
            .build(AutopilotVersion::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u64(capabilities).u64(uid).u32(flightSwVersion).u32(middlewareSwVersion).u32(osSwVersion)
                .u32(boardVersion).u16(vendorId).u16(productId).bytes(flightCustomVersion, 8)
                .bytes(middlewareCustomVersion, 8).bytes(osCustomVersion, 8).bytes(uid2, 18);
    }

    public static AutopilotVersion decode(PayloadReader r) {
        long capabilities = r.u64();
        long uid = r.u64();
        long flightSwVersion = r.u32();
        long middlewareSwVersion = r.u32();
        long osSwVersion = r.u32();
        long boardVersion = r.u32();
        int vendorId = r.u16();
        int productId = r.u16();
        byte[] flightCustomVersion = r.bytes(8);
        byte[] middlewareCustomVersion = r.bytes(8);
        byte[] osCustomVersion = r.bytes(8);
        byte[] uid2 = r.bytes(18);
        return new AutopilotVersion(capabilities, flightSwVersion, middlewareSwVersion, osSwVersion,
                boardVersion, flightCustomVersion, middlewareCustomVersion, osCustomVersion, vendorId,
                productId, uid, uid2);
    }

    /** Compares the arrays by content (a record's own equals compares array references). */
    @Override
    public boolean equals(Object other) {
        if (this == other) {
            return true;
        }
        if (!(other instanceof AutopilotVersion o)) {
            return false;
        }
        return capabilities == o.capabilities && flightSwVersion == o.flightSwVersion
                && middlewareSwVersion == o.middlewareSwVersion && osSwVersion == o.osSwVersion
                && boardVersion == o.boardVersion && Arrays.equals(flightCustomVersion, o.flightCustomVersion)
                && Arrays.equals(middlewareCustomVersion, o.middlewareCustomVersion)
                && Arrays.equals(osCustomVersion, o.osCustomVersion) && vendorId == o.vendorId
                && productId == o.productId && uid == o.uid && Arrays.equals(uid2, o.uid2);
    }

    @Override
    public int hashCode() {
        int h = 0;
        h = 31 * h + Long.hashCode(capabilities);
        h = 31 * h + Long.hashCode(flightSwVersion);
        h = 31 * h + Long.hashCode(middlewareSwVersion);
        h = 31 * h + Long.hashCode(osSwVersion);
        h = 31 * h + Long.hashCode(boardVersion);
        h = 31 * h + Arrays.hashCode(flightCustomVersion);
        h = 31 * h + Arrays.hashCode(middlewareCustomVersion);
        h = 31 * h + Arrays.hashCode(osCustomVersion);
        h = 31 * h + vendorId;
        h = 31 * h + productId;
        h = 31 * h + Long.hashCode(uid);
        h = 31 * h + Arrays.hashCode(uid2);
        return h;
    }

    @Override
    public String toString() {
        return "AutopilotVersion[capabilities=" + capabilities + ", flightSwVersion=" + flightSwVersion
                + ", middlewareSwVersion=" + middlewareSwVersion + ", osSwVersion=" + osSwVersion
                + ", boardVersion=" + boardVersion + ", flightCustomVersion="
                + Arrays.toString(flightCustomVersion) + ", middlewareCustomVersion="
                + Arrays.toString(middlewareCustomVersion) + ", osCustomVersion="
                + Arrays.toString(osCustomVersion) + ", vendorId=" + vendorId + ", productId=" + productId
                + ", uid=" + uid + ", uid2=" + Arrays.toString(uid2) + "]";
    }
}
