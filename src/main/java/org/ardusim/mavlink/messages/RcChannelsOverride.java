package org.ardusim.mavlink.messages;

import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.MessageDef;
import org.ardusim.mavlink.PayloadReader;
import org.ardusim.mavlink.PayloadWriter;

/** RC_CHANNELS_OVERRIDE (70): overrides RC input channels (us); 0 or UINT16_MAX releases a channel. */
public record RcChannelsOverride(int targetSystem, int targetComponent, int chan1Raw, int chan2Raw,
                                 int chan3Raw, int chan4Raw, int chan5Raw, int chan6Raw, int chan7Raw,
                                 int chan8Raw, int chan9Raw, int chan10Raw, int chan11Raw, int chan12Raw,
                                 int chan13Raw, int chan14Raw, int chan15Raw, int chan16Raw, int chan17Raw,
                                 int chan18Raw)
        implements MavlinkMessage {
    public static final int ID = 70;
    public static final MessageDef DEF = MessageDef.builder(ID, "RC_CHANNELS_OVERRIDE")
            .u8("target_system").u8("target_component").u16("chan1_raw").u16("chan2_raw").u16("chan3_raw")
            .u16("chan4_raw").u16("chan5_raw").u16("chan6_raw").u16("chan7_raw").u16("chan8_raw").extensions()
            .u16("chan9_raw").u16("chan10_raw").u16("chan11_raw").u16("chan12_raw").u16("chan13_raw")
            .u16("chan14_raw").u16("chan15_raw").u16("chan16_raw").u16("chan17_raw").u16("chan18_raw")
            .build(RcChannelsOverride::decode);

    @Override
    public MessageDef def() {
        return DEF;
    }

    @Override
    public void encode(PayloadWriter w) {
        w.u16(chan1Raw).u16(chan2Raw).u16(chan3Raw).u16(chan4Raw).u16(chan5Raw).u16(chan6Raw)
                .u16(chan7Raw).u16(chan8Raw).u8(targetSystem).u8(targetComponent).u16(chan9Raw).u16(chan10Raw)
                .u16(chan11Raw).u16(chan12Raw).u16(chan13Raw).u16(chan14Raw).u16(chan15Raw).u16(chan16Raw)
                .u16(chan17Raw).u16(chan18Raw);
    }

    public static RcChannelsOverride decode(PayloadReader r) {
        int chan1Raw = r.u16();
        int chan2Raw = r.u16();
        int chan3Raw = r.u16();
        int chan4Raw = r.u16();
        int chan5Raw = r.u16();
        int chan6Raw = r.u16();
        int chan7Raw = r.u16();
        int chan8Raw = r.u16();
        int targetSystem = r.u8();
        int targetComponent = r.u8();
        int chan9Raw = r.u16();
        int chan10Raw = r.u16();
        int chan11Raw = r.u16();
        int chan12Raw = r.u16();
        int chan13Raw = r.u16();
        int chan14Raw = r.u16();
        int chan15Raw = r.u16();
        int chan16Raw = r.u16();
        int chan17Raw = r.u16();
        int chan18Raw = r.u16();
        return new RcChannelsOverride(targetSystem, targetComponent, chan1Raw, chan2Raw, chan3Raw, chan4Raw,
                chan5Raw, chan6Raw, chan7Raw, chan8Raw, chan9Raw, chan10Raw, chan11Raw, chan12Raw, chan13Raw,
                chan14Raw, chan15Raw, chan16Raw, chan17Raw, chan18Raw);
    }
}
