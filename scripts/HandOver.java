import java.util.concurrent.locks.LockSupport;

/**
 * Two threads passing a turn back and forth with park/unpark, as virtual time's threads do at every hand-over:
 * microseconds per hand-over, for platform threads (where the OS puts them) or virtual threads (Java 21+, on the
 * JVM's scheduler). Run by scripts/bench-handover, which also runs it on one CPU.
 */
public final class HandOver {
    private static volatile int turn;

    public static void main(String[] args) throws Exception {
        boolean virtual = args.length > 0 && args[0].equals("virtual");
        int n = 200_000;
        Thread[] t = new Thread[2];
        for (int k = 0; k < 2; k++) {
            int me = k;
            Runnable r = () -> {
                for (int i = 0; i < n; i++) {
                    while (turn != me) {
                        LockSupport.park();
                    }
                    turn = 1 - me;
                    LockSupport.unpark(t[1 - me]);
                }
            };
            t[k] = virtual ? virtualThread(r) : new Thread(r);
        }
        long t0 = System.nanoTime();
        t[0].start();
        t[1].start();
        t[0].join();
        t[1].join();
        System.out.printf("%.2f%n", (System.nanoTime() - t0) / 1e3 / (2.0 * n));
    }

    /** Thread.ofVirtual().unstarted(r), by reflection so that this file compiles on Java 17 too. */
    private static Thread virtualThread(Runnable r) throws ReflectiveOperationException {
        Object builder = Thread.class.getMethod("ofVirtual").invoke(null);
        return (Thread) Class.forName("java.lang.Thread$Builder").getMethod("unstarted", Runnable.class)
                .invoke(builder, r);
    }
}
