package org.ardusim.protocol;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.ServiceConfigurationError;
import java.util.ServiceLoader;
import java.util.TreeSet;

/** The protocols on the class path, found by {@link ServiceLoader}. */
public final class Protocols {
    private Protocols() {
    }

    /** A fresh instance of every protocol found (one that fails to load is skipped). */
    public static List<Protocol> all(ClassLoader loader) {
        List<Protocol> out = new ArrayList<>();
        var it = ServiceLoader.load(Protocol.class, loader).iterator();
        while (true) {
            try {
                if (!it.hasNext()) {
                    break;
                }
                out.add(it.next());
            } catch (ServiceConfigurationError e) {
                org.slf4j.LoggerFactory.getLogger(Protocols.class).warn("a protocol could not be loaded: {}",
                        e.getMessage());
            }
        }
        return out;
    }

    /** The names of every protocol found, sorted. */
    public static List<String> names() {
        TreeSet<String> names = new TreeSet<>();
        for (Protocol p : all(loader())) {
            names.add(p.name());
        }
        return List.copyOf(names);
    }

    /**
     * A fresh instance of the protocol called {@code name} (ignoring case).
     *
     * @throws IllegalArgumentException {@code unknown protocol 'x' (found: mission, ...; ...)}
     */
    public static Protocol byName(String name) {
        List<String> found = new ArrayList<>();
        for (Protocol p : all(loader())) {
            if (p.name().toLowerCase(Locale.ROOT).equals(name.trim().toLowerCase(Locale.ROOT))) {
                return p;
            }
            found.add(p.name());
        }
        throw new IllegalArgumentException("unknown protocol '" + name + "' (found: "
                + String.join(", ", new TreeSet<>(found)) + "; one of your own needs its jar on the class path, "
                + "ARDUSIM_CLASSPATH for scripts/ardusim)");
    }

    private static ClassLoader loader() {
        ClassLoader cl = Thread.currentThread().getContextClassLoader();
        return cl != null ? cl : Protocols.class.getClassLoader();
    }
}
