package org.ardusim.time;

import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;

/**
 * Virtual threads (Java 21's {@code Thread.ofVirtual()}) for the experiment threads of virtual time, where the
 * runtime has them without pinning: from Java 24 on a virtual thread that blocks in {@code synchronized} or
 * {@code Object.wait} gives its carrier up (JEP 491), so protocol code needs no care it would not need anyway.
 * In virtual time one experiment thread runs at a time, and handing the turn from one virtual thread to another is a
 * continuation switch on a carrier instead of an operating-system wake-up (0.4–1.2 µs against 2.9–3.5 µs for two
 * threads on one CPU, about 30 µs on two: {@code scripts/bench-handover}). The project is built for Java 17, so they
 * are reached by reflection; on an older runtime, or with {@code -Dardusim.virtualThreads=false}, the experiment
 * threads are platform threads, and the experiment takes the same steps either way.
 */
public final class VirtualThreads {
    /** {@code -Dardusim.virtualThreads=false}: platform threads even where virtual ones would serve. */
    static final String PROPERTY = "ardusim.virtualThreads";
    /** The first Java whose virtual threads do not pin their carrier in {@code synchronized} (JEP 491). */
    static final int FIRST_FEATURE = 24;
    /** The JDK's property for the number of carrier threads of its virtual-thread scheduler. */
    static final String PARALLELISM = "jdk.virtualThreadScheduler.parallelism";
    /** The carriers the user asked for on the command line ({@code -D}), read before this class sets any. */
    private static final String USER_PARALLELISM = System.getProperty(PARALLELISM);
    private static final Method OF_VIRTUAL;
    private static final Method NAME;
    private static final Method UNSTARTED;

    static {
        Method ofVirtual = null;
        Method name = null;
        Method unstarted = null;
        if (Runtime.version().feature() >= FIRST_FEATURE && !"false".equalsIgnoreCase(System.getProperty(PROPERTY))) {
            try {
                ofVirtual = Thread.class.getMethod("ofVirtual");
                name = ofVirtual.getReturnType().getMethod("name", String.class);
                unstarted = Class.forName("java.lang.Thread$Builder").getMethod("unstarted", Runnable.class);
            } catch (ReflectiveOperationException e) {
                ofVirtual = null;   // a runtime without them after all: platform threads
            }
        }
        OF_VIRTUAL = ofVirtual;
        NAME = name;
        UNSTARTED = unstarted;
    }

    private VirtualThreads() {
    }

    /**
     * Gives the JVM's virtual-thread scheduler {@code n} carrier threads, one per experiment that runs at once in this
     * JVM (one experiment's threads take turns, so a second carrier would only take its turns away to another CPU and
     * wake it: 200 UAVs with communications 1.3–1.5 times as slow with the default, one per core), unless the user
     * gave {@code -Djdk.virtualThreadScheduler.parallelism}. Only before the first virtual thread: the JDK reads it
     * once.
     */
    public static synchronized void carriers(int n) {
        if (USER_PARALLELISM == null && n >= 1) {
            System.setProperty(PARALLELISM, Integer.toString(n));
        }
    }

    /** Whether {@link #unstarted} makes virtual threads here. */
    public static boolean available() {
        return OF_VIRTUAL != null;
    }

    /** What the experiment threads are here, for a person reading the console. */
    public static String describe() {
        int java = Runtime.version().feature();
        return available() ? "virtual threads (Java " + java + ")" : "platform threads (Java " + java
                + (java < FIRST_FEATURE ? "; Java " + FIRST_FEATURE + "+ runs virtual ones, faster)"
                        : "; -D" + PROPERTY + "=false)");
    }

    /** A virtual thread named {@code name} running {@code body}, not started; only when {@link #available()}. */
    static Thread unstarted(String name, Runnable body) {
        try {
            Object builder = NAME.invoke(OF_VIRTUAL.invoke(null), name);
            return (Thread) UNSTARTED.invoke(builder, body);
        } catch (IllegalAccessException e) {
            throw new IllegalStateException("Thread.ofVirtual is not accessible", e);
        } catch (InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException r) {
                throw r;
            }
            if (cause instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException(cause);
        }
    }
}
