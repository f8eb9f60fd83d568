package org.ardusim.copter;

/**
 * The last STATUSTEXTs of one vehicle, numbered: a request remembers {@link #mark()} when it starts and joins
 * {@link #since} into its reason when refused ({@code DENIED: PreArm: GPS not ready}). Loop-confined.
 */
final class StatusTexts {
    private final String[] ring = new String[16];
    private long count;

    void add(String text) {
        ring[(int) (count % ring.length)] = text;
        count++;
    }

    /** The number of texts so far: the mark of "from now on". */
    long mark() {
        return count;
    }

    /** The texts since {@code mark} that start with {@code prefix}, joined with "; ", or null when none. */
    String since(long mark, String prefix) {
        StringBuilder sb = new StringBuilder();
        for (long i = Math.max(mark, count - ring.length); i < count; i++) {
            String t = ring[(int) (i % ring.length)];
            if (t.startsWith(prefix)) {
                sb.append(sb.length() > 0 ? "; " : "").append(t);
            }
        }
        return sb.length() == 0 ? null : sb.toString();
    }

    /** Every text since {@code mark}, joined, or null when none. */
    String since(long mark) {
        return since(mark, "");
    }
}
