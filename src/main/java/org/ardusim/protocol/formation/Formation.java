package org.ardusim.protocol.formation;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

/**
 * Formation shapes. {@link #slots} gives {@code count} slots {@code spacingM} or more apart, slot 0 being the
 * master's own place at (0, 0) and the others around it:
 * <ul>
 * <li>{@code LINE}: abreast, perpendicular to the heading, alternating right and left of the master;</li>
 * <li>{@code MATRIX}: a square-ish grid of ⌈√n⌉ columns, centred on the master (the grid cell nearest the
 * centre is the master's);</li>
 * <li>{@code CIRCLE}: the master in the centre, the others evenly on a circle whose radius keeps neighbours
 * {@code spacingM} apart (never smaller than {@code spacingM});</li>
 * <li>{@code RANDOM}: uniform in a square around the master, every pair at least {@code spacingM} apart,
 * reproducible from {@code seed}.</li>
 * </ul>
 */
public enum Formation {
    LINE, MATRIX, CIRCLE, RANDOM;

    /** Parses a name case-insensitively, naming the choices when it is unknown. */
    public static Formation parse(String name) {
        try {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("formation must be one of line, matrix, circle, random; got '"
                    + name + "'");
        }
    }

    /** The slots of {@code count} UAVs; {@code seed} matters only for RANDOM. */
    public List<Slot> slots(int count, double spacingM, long seed) {
        if (count < 1) {
            throw new IllegalArgumentException("count must be ≥ 1, got " + count);
        }
        if (!(spacingM > 0) || Double.isInfinite(spacingM)) {
            throw new IllegalArgumentException("spacingM must be > 0, got " + spacingM);
        }
        List<Slot> out = new ArrayList<>(count);
        switch (this) {
            case LINE -> {
                for (int i = 0; i < count; i++) {
                    int k = (i + 1) / 2;
                    out.add(new Slot((i % 2 == 1 ? k : -k) * spacingM, 0));
                }
            }
            case MATRIX -> out.addAll(matrix(count, spacingM));
            case CIRCLE -> {
                out.add(new Slot(0, 0));
                int ring = count - 1;
                double radius = ring <= 1 ? spacingM
                        : Math.max(spacingM, spacingM / (2 * Math.sin(Math.PI / ring)));
                for (int i = 0; i < ring; i++) {
                    double a = 2 * Math.PI * i / ring;
                    out.add(new Slot(radius * Math.sin(a), radius * Math.cos(a)));
                }
            }
            case RANDOM -> out.addAll(random(count, spacingM, seed));
            default -> throw new AssertionError(this);
        }
        return List.copyOf(out);
    }

    private static List<Slot> matrix(int count, double spacingM) {
        int cols = (int) Math.ceil(Math.sqrt(count));
        int rows = (int) Math.ceil(count / (double) cols);
        List<Slot> cells = new ArrayList<>(count);
        for (int k = 0; k < count; k++) {
            int r = k / cols;
            int c = k % cols;
            cells.add(new Slot((c - (cols - 1) / 2.0) * spacingM, ((rows - 1) / 2.0 - r) * spacingM));
        }
        // the cell nearest the centre becomes the master's: shift the grid so that it is at (0, 0), slot 0
        int centre = 0;
        for (int k = 1; k < count; k++) {
            if (cells.get(k).rangeM() < cells.get(centre).rangeM() - 1e-9) {
                centre = k;
            }
        }
        Slot c = cells.get(centre);
        List<Slot> out = new ArrayList<>(count);
        out.add(new Slot(0, 0));
        for (int k = 0; k < count; k++) {
            if (k != centre) {
                out.add(new Slot(cells.get(k).rightM() - c.rightM(), cells.get(k).forwardM() - c.forwardM()));
            }
        }
        return out;
    }

    private static List<Slot> random(int count, double spacingM, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        // a square with about twice the area a packed grid needs: rejection sampling stays fast
        double half = spacingM * Math.ceil(Math.sqrt(2.0 * count)) / 2;
        List<Slot> out = new ArrayList<>(count);
        out.add(new Slot(0, 0));
        int tries = 0;
        while (out.size() < count) {
            Slot s = new Slot(rnd.nextDouble(-half, half), rnd.nextDouble(-half, half));
            boolean free = true;
            for (Slot o : out) {
                if (o.distanceM(s) < spacingM) {
                    free = false;
                    break;
                }
            }
            if (free) {
                out.add(s);
            } else if (++tries > 10_000 * count) {
                half *= 1.25;   // crowded: widen the square (deterministically, so still reproducible)
                tries = 0;
            }
        }
        return out;
    }
}
