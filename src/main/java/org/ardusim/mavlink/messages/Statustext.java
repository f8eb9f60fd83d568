package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** STATUSTEXT (253): a text message with a severity (MAV_SEVERITY); long texts are split into chunks sharing an id. */
public record Statustext(int severity, String text, int id, int chunkSeq)
        implements MavlinkMessage {
    public static final int ID = 253;
    public static final MessageDef DEF = MessageDef.builder(ID, "STATUSTEXT")
            .u8("severity").chars("text", 50).extensions().u16("id").u8("chunk_seq")
            .build(Statustext::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u8(severity).chars(text, 50).u16(id).u8(chunkSeq);
    }

    public static Statustext decode(PayloadReader r) {
        return new Statustext(r.u8(), r.chars(50), r.u16(), r.u8());
    }
}
