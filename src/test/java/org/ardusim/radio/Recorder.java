package org.ardusim.radio;

import java.util.ArrayList;
import java.util.List;

/** A {@link MediumObserver} that keeps every transmission and outcome, for assertions and offline checks. */
final class Recorder implements MediumObserver {

    record Tx(long frameId, int sender, int bytes, long requestNanos, long readyNanos, long startNanos,
            long endNanos, boolean waitedOwnFrame, boolean waitedCarrier) {}

    record Rx(long frameId, int receiver, ReceptionOutcome outcome, long atNanos) {}

    private final List<Tx> transmissions = new ArrayList<>();
    private final List<Rx> outcomes = new ArrayList<>();

    @Override
    public synchronized void onTransmission(long frameId, int sender, int payloadBytes, long requestNanos,
            long readyNanos, long startNanos, long endNanos, boolean waitedOwnFrame, boolean waitedCarrier) {
        transmissions.add(new Tx(frameId, sender, payloadBytes, requestNanos, readyNanos, startNanos, endNanos,
                waitedOwnFrame, waitedCarrier));
    }

    @Override
    public synchronized void onOutcome(long frameId, int receiver, ReceptionOutcome outcome, long atNanos) {
        outcomes.add(new Rx(frameId, receiver, outcome, atNanos));
    }

    synchronized List<Tx> transmissions() {
        return List.copyOf(transmissions);
    }

    synchronized List<Rx> outcomes() {
        return List.copyOf(outcomes);
    }

    synchronized Tx frameOf(int sender, int nth) {
        int seen = 0;
        for (Tx t : transmissions) {
            if (t.sender() == sender && seen++ == nth) {
                return t;
            }
        }
        throw new AssertionError("UAV " + sender + " has no frame #" + nth + " in " + transmissions);
    }

    synchronized ReceptionOutcome outcome(long frameId, int receiver) {
        for (Rx r : outcomes) {
            if (r.frameId() == frameId && r.receiver() == receiver) {
                return r.outcome();
            }
        }
        return null;
    }
}
