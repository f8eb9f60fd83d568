package org.ardusim.copter;

import java.util.Arrays;
import java.util.function.Consumer;
import java.util.function.IntSupplier;
import org.ardusim.link.Cancellable;
import org.ardusim.link.EventLoop;
import org.ardusim.mavlink.MavlinkMessage;
import org.ardusim.mavlink.messages.RcChannelsOverride;

/**
 * The "throttle on" kind: an RC override of channels 1..8, resent every refresh period while it holds (ArduPilot
 * drops an override after RC_OVERRIDE_TIME, 3 s), until released. Loop-confined.
 */
final class RcOverride {
    /** RC_CHANNELS_OVERRIDE's "leave this channel alone". */
    static final int IGNORE = 65535;

    private final EventLoop loop;
    private final long refreshNanos;
    private final Consumer<MavlinkMessage> send;
    private final IntSupplier targetSys;
    private final IntSupplier targetComp;
    private int[] channels;
    private Cancellable timer;

    RcOverride(EventLoop loop, long refreshNanos, Consumer<MavlinkMessage> send, IntSupplier targetSys,
               IntSupplier targetComp) {
        this.loop = loop;
        this.refreshNanos = refreshNanos;
        this.send = send;
        this.targetSys = targetSys;
        this.targetComp = targetComp;
    }

    /** Why {@code channelsPwm} is not an override, or null when it is one. */
    static String invalid(int... channelsPwm) {
        if (channelsPwm.length == 0 || channelsPwm.length > 8) {
            return "RC override takes 1 to 8 channels";
        }
        for (int v : channelsPwm) {
            if (v != 0 && v != IGNORE && (v < 800 || v > 2200)) {
                return "RC value " + v + " outside 800..2200 (0 release, 65535 ignore)";
            }
        }
        return null;
    }

    /** Holds {@code channelsPwm} (the rest ignored) from now on; the message to send at once. */
    MavlinkMessage hold(int... channelsPwm) {
        int[] ch = new int[8];
        Arrays.fill(ch, IGNORE);
        System.arraycopy(channelsPwm, 0, ch, 0, channelsPwm.length);
        channels = ch;
        if (timer == null) {
            timer = loop.schedule(this::refresh, refreshNanos);
        }
        return message(ch);
    }

    /** Stops overriding; the message that hands every channel back. */
    MavlinkMessage release() {
        stop();
        return message(new int[8]);
    }

    /** Stops the refresh without a word to the vehicle (closing). */
    void stop() {
        channels = null;
        if (timer != null) {
            timer.cancel();
            timer = null;
        }
    }

    private void refresh() {
        timer = null;
        if (channels != null) {
            send.accept(message(channels));
            timer = loop.schedule(this::refresh, refreshNanos);
        }
    }

    private MavlinkMessage message(int[] c) {
        return new RcChannelsOverride(targetSys.getAsInt(), targetComp.getAsInt(), c[0], c[1], c[2], c[3], c[4], c[5],
                c[6], c[7], 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    }
}
