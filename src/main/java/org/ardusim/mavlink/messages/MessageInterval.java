package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** MESSAGE_INTERVAL (244): the interval (us) at which a message is sent. */
public record MessageInterval(int messageId, int intervalUs)
        implements MavlinkMessage {
    public static final int ID = 244;
    public static final MessageDef DEF = MessageDef.builder(ID, "MESSAGE_INTERVAL")
            .u16("message_id").i32("interval_us")
            .build(MessageInterval::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.i32(intervalUs).u16(messageId);
    }

    public static MessageInterval decode(PayloadReader r) {
        int intervalUs = r.i32();
        int messageId = r.u16();
        return new MessageInterval(messageId, intervalUs);
    }
}
