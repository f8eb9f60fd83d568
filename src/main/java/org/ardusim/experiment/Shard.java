package org.ardusim.experiment;

import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.ardusim.experiment.config.ConfigException;

/**
 * One of N parts of a sweep ({@code batch --shard I/N}): every N-th run starting at run I, I from 0 — the runs
 * whose index modulo N is I. 0-based so that a Slurm job array {@code --array=0-(N-1)} passes
 * {@code $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT} as it is, and GNU parallel {@code --shard {}/N ::: 0 1 ... N-1}.
 * Interleaved rather than in consecutive slices, so that each shard gets a share of every part of the sweep (the
 * first key varies slowest: slices would give one shard all the runs of its largest value).
 *
 * @param index I, 0 ≤ I &lt; N
 * @param count N, at least 1
 */
public record Shard(int index, int count) {
    /** The whole sweep: shard 0/1. */
    public static final Shard ALL = new Shard(0, 1);
    private static final Pattern FORM = Pattern.compile("\\s*(\\d+)\\s*/\\s*(\\d+)\\s*");

    public Shard {
        if (count < 1 || index < 0 || index >= count) {
            throw new IllegalArgumentException("a shard is I/N with 0 <= I < N, got " + index + "/" + count);
        }
    }

    /**
     * Reads {@code I/N}; a bad one is one line saying what is wrong and how to fix it (e.g. {@code 4/4}: I is
     * 0-based, so a Slurm array runs {@code --array=0-3}).
     */
    public static Shard parse(String text) throws ConfigException {
        String t = text == null ? "" : text;
        Matcher m = FORM.matcher(t);
        if (!m.matches()) {
            String hint = t.startsWith("/") || t.endsWith("/") || t.isBlank()
                    ? " (an empty I or N: is $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT set? only inside an array job)"
                    : "";
            throw new ConfigException("--shard must be I/N, the 0-based shard I of N (0 <= I < N), e.g. --shard 0/4;"
                    + " got '" + t + "'" + hint);
        }
        int i;
        int n;
        try {
            i = Integer.parseInt(m.group(1));
            n = Integer.parseInt(m.group(2));
        } catch (NumberFormatException e) {
            throw new ConfigException("--shard " + t.strip() + ": a number too large");
        }
        if (n < 1) {
            throw new ConfigException("--shard " + t.strip() + ": N (the number of shards) must be at least 1");
        }
        if (i >= n) {
            throw new ConfigException("--shard " + t.strip() + ": I is 0-based, 0.." + (n - 1) + " for N = " + n
                    + " (a Slurm array: --array=0-" + (n - 1) + " with --shard "
                    + "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
        }
        return new Shard(i, n);
    }

    /** Whether run {@code run} (its 0-based index in the sweep) is one of this shard's. */
    public boolean contains(int run) {
        return run % count == index;
    }

    /** This shard's runs of {@code runs}, in sweep order. */
    public List<Sweep.Run> of(List<Sweep.Run> runs) {
        return runs.stream().filter(r -> contains(r.index())).toList();
    }

    /** Whether this is the whole sweep (0/1). */
    public boolean all() {
        return count == 1;
    }

    /** The folder a shard's results go into, inside the output folder: {@code shard-1-of-4}. */
    public String folderName() {
        return "shard-" + index + "-of-" + count;
    }

    /** {@code I/N}. */
    @Override
    public String toString() {
        return index + "/" + count;
    }
}
