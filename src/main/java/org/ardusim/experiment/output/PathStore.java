package org.ardusim.experiment.output;

import java.io.Closeable;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.AbstractMap;
import java.util.AbstractSet;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.NoSuchElementException;
import java.util.Set;

/**
 * Every UAV's recorded path while a run goes on, kept on disk so that memory does not grow with the length of the
 * run: each UAV fills a block of {@value #BLOCK_SAMPLES} samples in memory, and a full block is appended to one
 * spool file. Reading a path back ({@link #path}) gives exactly the samples that were added (every field as it
 * was, bit for bit). {@link #view()} is a map from UAV id to path that reads each path when it is asked for and
 * keeps nothing, so writers that go through the UAVs one at a time hold one path at a time.
 *
 * <p>Memory: {@code uavs × BLOCK_SAMPLES × RECORD_BYTES} (about 9.5 KB a UAV) plus one offset per full block. Adding
 * and reading are synchronized; {@link #close()} deletes the spool file.
 */
public final class PathStore implements Closeable {
    /** Samples a UAV gathers in memory before they go to the spool file. */
    public static final int BLOCK_SAMPLES = 128;
    static final int RECORD_BYTES = 9 * Double.BYTES + Short.BYTES;
    private static final int BLOCK_BYTES = BLOCK_SAMPLES * RECORD_BYTES;

    private final Path file;
    private final FileChannel channel;
    private final ByteBuffer[] open;
    private final int[] counts;
    private final long[][] blocks;
    private final int[] blockCount;
    private final List<String> modes = new ArrayList<>();
    private long end;
    private IOException failure;
    private boolean closed;

    /** A store for {@code uavs} UAVs spooling into {@code file} (created, or emptied when it exists). */
    public PathStore(Path file, int uavs) throws IOException {
        if (uavs < 0) {
            throw new IllegalArgumentException("UAV count must be >= 0, got " + uavs);
        }
        this.file = file;
        this.channel = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.TRUNCATE_EXISTING,
                StandardOpenOption.READ, StandardOpenOption.WRITE);
        open = new ByteBuffer[uavs];
        counts = new int[uavs];
        blocks = new long[uavs][];
        blockCount = new int[uavs];
    }

    /** The number of UAVs. */
    public int uavs() {
        return open.length;
    }

    /** The spool file (deleted by {@link #close()}). */
    public Path file() {
        return file;
    }

    /** Appends one sample to UAV {@code uav}'s path; a failure to write the spool is reported by {@link #path}. */
    public synchronized void add(int uav, PathSample s) {
        if (closed) {
            throw new IllegalStateException("path store closed");
        }
        ByteBuffer b = open[uav];
        if (b == null) {
            b = ByteBuffer.allocate(BLOCK_BYTES);
            open[uav] = b;
        }
        b.putDouble(s.timeS()).putDouble(s.latDeg()).putDouble(s.lonDeg()).putDouble(s.altM()).putDouble(s.xM())
                .putDouble(s.yM()).putDouble(s.zM()).putDouble(s.speedMps()).putDouble(s.headingDeg())
                .putShort(modeIndex(s.mode()));
        counts[uav]++;
        if (!b.hasRemaining()) {
            spool(uav, b);
        }
    }

    /** How many samples UAV {@code uav} has. */
    public synchronized int size(int uav) {
        return counts[uav];
    }

    /** UAV {@code uav}'s whole path, read back; throws when the spool file could not be written or read. */
    public synchronized List<PathSample> path(int uav) throws IOException {
        if (failure != null) {
            throw new IOException("the recorded paths are incomplete: " + failure.getMessage(), failure);
        }
        List<PathSample> out = new ArrayList<>(counts[uav]);
        ByteBuffer block = ByteBuffer.allocate(BLOCK_BYTES);
        for (int k = 0; k < blockCount[uav]; k++) {
            block.clear();
            long at = blocks[uav][k];
            while (block.hasRemaining()) {
                if (channel.read(block, at + block.position()) < 0) {
                    throw new IOException(file + ": spool file shorter than written");
                }
            }
            block.flip();
            decode(block, out);
        }
        if (open[uav] != null) {
            decode(open[uav].duplicate().flip(), out);
        }
        return out;
    }

    /**
     * Every UAV's path by id, ascending, read from the store each time an entry's value is first asked for (an
     * entry keeps its value; the map keeps nothing). A read failure is an {@link UncheckedIOException}.
     */
    public Map<Integer, List<PathSample>> view() {
        return new View();
    }

    /**
     * {@code paths} in ascending UAV order without reading them: itself when it is a store's {@link #view()} or a
     * naturally ordered sorted map, else a sorted copy.
     */
    public static Map<Integer, List<PathSample>> ascending(Map<Integer, List<PathSample>> paths) {
        if (paths instanceof View || paths instanceof java.util.SortedMap<?, ?> m && m.comparator() == null) {
            return paths;
        }
        return new java.util.TreeMap<>(paths);
    }

    @Override
    public synchronized void close() throws IOException {
        if (closed) {
            return;
        }
        closed = true;
        Arrays.fill(open, null);
        try {
            channel.close();
        } finally {
            Files.deleteIfExists(file);
        }
    }

    private void spool(int uav, ByteBuffer b) {
        b.flip();
        long at = end;
        try {
            while (b.hasRemaining()) {
                channel.write(b, at + b.position());
            }
            end += BLOCK_BYTES;
            long[] list = blocks[uav];
            if (list == null) {
                list = new long[8];
            } else if (blockCount[uav] == list.length) {
                list = Arrays.copyOf(list, list.length * 2);
            }
            list[blockCount[uav]++] = at;
            blocks[uav] = list;
        } catch (IOException e) {
            if (failure == null) {
                failure = e;
            }
        }
        b.clear();
    }

    private short modeIndex(String mode) {
        int i = modes.indexOf(mode);
        if (i < 0) {
            if (modes.size() == Short.MAX_VALUE) {
                throw new IllegalStateException("more than " + Short.MAX_VALUE + " distinct mode names");
            }
            modes.add(mode);
            i = modes.size() - 1;
        }
        return (short) i;
    }

    private void decode(ByteBuffer b, List<PathSample> out) {
        while (b.remaining() >= RECORD_BYTES) {
            out.add(new PathSample(b.getDouble(), b.getDouble(), b.getDouble(), b.getDouble(), b.getDouble(),
                    b.getDouble(), b.getDouble(), b.getDouble(), b.getDouble(), modes.get(b.getShort())));
        }
    }

    private final class View extends AbstractMap<Integer, List<PathSample>> {
        @Override
        public int size() {
            return open.length;
        }

        @Override
        public boolean containsKey(Object key) {
            return key instanceof Integer i && i >= 0 && i < open.length;
        }

        @Override
        public List<PathSample> get(Object key) {
            return containsKey(key) ? read((Integer) key) : null;
        }

        @Override
        public Set<Entry<Integer, List<PathSample>>> entrySet() {
            return new AbstractSet<>() {
                @Override
                public int size() {
                    return open.length;
                }

                @Override
                public Iterator<Entry<Integer, List<PathSample>>> iterator() {
                    return new Iterator<>() {
                        private int next;

                        @Override
                        public boolean hasNext() {
                            return next < open.length;
                        }

                        @Override
                        public Entry<Integer, List<PathSample>> next() {
                            if (!hasNext()) {
                                throw new NoSuchElementException();
                            }
                            return new LazyEntry(next++);
                        }
                    };
                }
            };
        }
    }

    private final class LazyEntry implements Map.Entry<Integer, List<PathSample>> {
        private final int uav;
        private List<PathSample> value;

        LazyEntry(int uav) {
            this.uav = uav;
        }

        @Override
        public Integer getKey() {
            return uav;
        }

        @Override
        public List<PathSample> getValue() {
            if (value == null) {
                value = read(uav);
            }
            return value;
        }

        @Override
        public List<PathSample> setValue(List<PathSample> v) {
            throw new UnsupportedOperationException("recorded paths are read-only");
        }
    }

    private List<PathSample> read(int uav) {
        try {
            return java.util.Collections.unmodifiableList(path(uav));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
