package org.ardusim.plot;

import java.awt.Color;

/**
 * One colour per UAV that stays distinguishable for hundreds of UAVs: hues spaced by the golden angle (so
 * neighbouring ids are never similar), with saturation and brightness cycling through three levels so that
 * ids whose hues come close again still differ. The first ten are hand-picked (a Tableau-like set readable on
 * both map tiles and the grid).
 */
public final class UavPalette {
    private static final int[] FIRST = {0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x17becf, 0xe377c2,
        0x8c564b, 0xbcbd22, 0x393b79};
    private static final float GOLDEN = 0.618034f;
    private static final float[] SATURATION = {0.85f, 0.65f, 0.95f};
    private static final float[] BRIGHTNESS = {0.80f, 0.62f, 0.92f};

    private UavPalette() {
    }

    /** The colour of a UAV id (any int; negatives wrap). */
    public static Color color(int uavId) {
        int id = Math.floorMod(uavId, Integer.MAX_VALUE);
        if (id < FIRST.length) {
            return new Color(FIRST[id]);
        }
        float hue = (id * GOLDEN) % 1f;
        int level = (id / 7) % 3;
        return Color.getHSBColor(hue, SATURATION[level], BRIGHTNESS[level]);
    }
}
