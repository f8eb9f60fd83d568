package org.ardusim.cli;

import java.io.PrintStream;
import org.ardusim.experiment.ExperimentListener;
import org.ardusim.experiment.ExperimentProgress;
import org.ardusim.experiment.ExperimentState;
import org.ardusim.experiment.ReadinessProgress;
import org.ardusim.experiment.collision.CollisionEvent;

/**
 * {@code run}'s status on standard error. On a terminal ({@link ConsoleLine#terminal()}) one line redrawn in
 * place: the wait for the UAVs to be ready to arm, then the test's {@link ExperimentProgress#statusLine()} (state,
 * simulated time, UAVs flying, waypoints reached of total, collisions, estimated time left); the start of the
 * test, collisions, notices (ports moved), the test's last progress line and the end stay printed. Elsewhere (a
 * pipe, a file, CI) plain lines: every state change, every notice and collision, and a progress line every
 * {@code everyS} wall seconds (0: none).
 */
final class StatusLine implements ExperimentListener {
    private final ConsoleLine console;
    private final long everyNanos;
    private long lastPrint;
    private String lastProgress;

    StatusLine(PrintStream out, boolean tty, double everyS) {
        this.console = new ConsoleLine(out, tty);
        this.everyNanos = everyS <= 0 ? Long.MAX_VALUE : (long) (everyS * 1e9);
    }

    @Override
    public synchronized void stateChanged(ExperimentState from, ExperimentState to) {
        if (from == ExperimentState.TEST_IN_PROGRESS && lastProgress != null && console.tty()) {
            console.keep(lastProgress);   // the test's last figures stay on the screen
        }
        if (to == ExperimentState.TEST_IN_PROGRESS || to == ExperimentState.SHUTTING_DOWN || !console.tty()) {
            console.keep(to.name());
        } else {
            console.update(to.name());
        }
    }

    @Override
    public synchronized void notice(String line) {
        console.keep(line);
    }

    @Override
    public synchronized void collision(CollisionEvent event) {
        console.keep("COLLISION " + event.describe());
    }

    @Override
    public synchronized void readiness(ReadinessProgress p) {
        boolean done = p.ready() == p.total();
        if (console.tty()) {
            if (done) {
                console.keep(p.statusLine());
            } else {
                console.update(p.statusLine());
            }
        } else if (done || due()) {
            plain(p.statusLine());
        }
    }

    @Override
    public synchronized void progress(ExperimentProgress p) {
        lastProgress = p.statusLine();
        if (console.tty()) {
            console.update(p.statusLine());
        } else if (due()) {
            plain(p.statusLine());
        }
    }

    private boolean due() {
        return lastPrint == 0 || System.nanoTime() - lastPrint >= everyNanos;
    }

    private void plain(String line) {
        console.keep(line);
        lastPrint = System.nanoTime();
    }

    /** Ends a line left updating, before the outcome is printed. */
    synchronized void end() {
        console.end();
    }
}
