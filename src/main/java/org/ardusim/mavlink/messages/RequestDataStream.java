package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** REQUEST_DATA_STREAM (66): asks for a data stream at a rate (Hz); deprecated in favour of SET_MESSAGE_INTERVAL. */
public record RequestDataStream(int targetSystem, int targetComponent, int reqStreamId, int reqMessageRate,
                                int startStop)
        implements MavlinkMessage {
    public static final int ID = 66;
    public static final MessageDef DEF = MessageDef.builder(ID, "REQUEST_DATA_STREAM")
            .u8("target_system").u8("target_component").u8("req_stream_id").u16("req_message_rate")
            .u8("start_stop")
            .build(RequestDataStream::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(reqMessageRate).u8(targetSystem).u8(targetComponent).u8(reqStreamId).u8(startStop);
    }

    public static RequestDataStream decode(PayloadReader r) {
        int reqMessageRate = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int reqStreamId = r.u8();
        int startStop = r.u8();
        return new RequestDataStream(targetSystem, targetComponent, reqStreamId, reqMessageRate, startStop);
    }
}
