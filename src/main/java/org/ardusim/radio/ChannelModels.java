package org.ardusim.radio;

import java.util.List;
import java.util.Locale;

/** Looks channel models up by their configuration name. */
public final class ChannelModels {

    public static final List<String> NAMES =
            List.of(UnrestrictedChannel.NAME, FixedRangeChannel.NAME, Wifi80211aChannel.NAME);

    private ChannelModels() {}

    /**
     * The model called {@code name} (case-insensitive); {@code rangeM} is used by
     * {@code FIXED_RANGE} only.
     */
    public static ChannelModel byName(String name, double rangeM) {
        String key = name == null ? "" : name.trim().toUpperCase(Locale.ROOT);
        switch (key) {
            case UnrestrictedChannel.NAME:
                return new UnrestrictedChannel();
            case FixedRangeChannel.NAME:
                return new FixedRangeChannel(rangeM);
            case Wifi80211aChannel.NAME:
                return new Wifi80211aChannel();
            default:
                throw new IllegalArgumentException("unknown channel model '" + name + "', expected one of " + NAMES);
        }
    }
}
