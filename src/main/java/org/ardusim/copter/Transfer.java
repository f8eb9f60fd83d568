package org.ardusim.copter;

import org.ardusim.link.Cancellable;
import org.ardusim.link.EventLoop;
import org.ardusim.mavlink.MavlinkMessage;

/**
 * The base of the Controller's sub-protocols (commands, parameters, missions), after MAVSDK's transfer clients: a
 * request in flight is a small work item with its own states (the Controller's states), one {@code process<Message>}
 * handler per message it reacts to and a {@code processTimeout}. One work item runs at a time; the Controller's
 * request queue decides which.
 *
 * <p>Loop-confined: every method runs on the Controller's loop, and the timer is a timer of that loop (a
 * {@code ManualLoop} in tests: a fake clock, with a recording {@link Host} instead of a link).
 */
abstract class Transfer {
    /** What a work item needs from its owner. */
    interface Host {
        /** Sends one message to the vehicle. */
        void send(MavlinkMessage m);

        /** The running work item moved to {@code state}. */
        void enter(ControllerState state);

        /** The running work item ended with {@code result} (its last message already sent). */
        void finished(CommandResult result);

        /** The STATUSTEXTs the vehicle sent since the work item started, joined, or null. */
        String vehicleTexts();

        int targetSystem();

        int targetComponent();

        /** Who the vehicle is, for a refusal without a reason: {@code UAV 3 (mode GUIDED)}. */
        default String who() {
            return "the vehicle";
        }
    }

    final EventLoop loop;
    final Host host;
    private WorkItem running;
    private Cancellable timer;

    Transfer(EventLoop loop, Host host) {
        this.loop = loop;
        this.host = host;
    }

    /** Starts {@code w}: it sends its first message and enters its first state. */
    final void start(WorkItem w) {
        if (running != null) {
            throw new IllegalStateException("work item " + running.name + " still running");
        }
        running = w;
        w.attempts = 0;
        w.start();
    }

    /** The work item in flight, or null. */
    final WorkItem running() {
        return running;
    }

    /** Drops the work item in flight without a word to the vehicle (link lost, closed). */
    final void cancel() {
        stopTimer();
        running = null;
    }

    final void send(MavlinkMessage m) {
        host.send(m);
    }

    final void armTimer(WorkItem w, long nanos) {
        stopTimer();
        timer = loop.schedule(() -> {
            timer = null;
            if (running == w) {
                w.processTimeout();
            }
        }, nanos);
    }

    private void stopTimer() {
        if (timer != null) {
            timer.cancel();
            timer = null;
        }
    }

    private void end(WorkItem w, CommandResult result) {
        if (running != w) {
            return;
        }
        stopTimer();
        running = null;
        host.finished(result);
    }

    /** One request in flight; its state is one of the Controller's. Handlers ignore what they do not expect. */
    abstract class WorkItem {
        final String name;
        ControllerState state;
        int attempts;

        WorkItem(String name) {
            this.name = name;
        }

        abstract void start();

        /** The step's answer did not come: resend, or give up after the retries. */
        abstract void processTimeout();

        final void enter(ControllerState next) {
            state = next;
            host.enter(next);
        }

        final void finish(CommandResult result) {
            end(this, result);
        }

        /**
         * True when the retries are used up: then it has ended with TIMEOUT. Else counts one more attempt.
         */
        final boolean exhausted(int retries, String waitedFor) {
            if (attempts >= retries) {
                finish(CommandResult.of(CommandResult.Status.TIMEOUT, "no " + waitedFor + " for " + name + " after "
                        + (retries + 1) + " attempts"));
                return true;
            }
            attempts++;
            return false;
        }
    }
}
