package org.ardusim.copter;

/**
 * The states of a Controller's state machine (drawn in docs/architecture.md). {@link #IDLE} is the paper's
 * "OK": connected, nothing in flight. Each interaction kind has its own waiting states; exactly one
 * request is in flight per UAV and the rest wait in a FIFO queue.
 */
public enum ControllerState {
    /** Link not up yet, or up without a vehicle heartbeat yet. Requests fail at once with LINK_LOST. */
    CONNECTING,
    /** Connected, nothing in flight: the next queued request starts here. */
    IDLE,
    /**
     * Simple command: COMMAND_LONG sent, waiting for its COMMAND_ACK (resent with confirmation+1); after a refusal
     * without a reason yet, a quarter timeout more for the STATUSTEXT ArduPilot sends after its ACK.
     */
    COMMAND_WAIT_ACK,
    /** Throttle-on kind: a message with no answer (RC override, position/velocity target) is being sent. */
    SENDING_NO_ACK,
    /** PARAM_REQUEST_READ sent, waiting for the PARAM_VALUE of that name. */
    PARAM_GET_WAIT_VALUE,
    /** PARAM_SET sent, waiting for the PARAM_VALUE echo. */
    PARAM_SET_WAIT_VALUE,
    /**
     * Set current: MAV_CMD_DO_SET_MISSION_CURRENT sent, waiting for its COMMAND_ACK; or (a vehicle without that
     * command) MISSION_SET_CURRENT sent, waiting for MISSION_CURRENT with that seq.
     */
    MISSION_SET_CURRENT_WAIT,
    /** MISSION_CLEAR_ALL sent, waiting for MISSION_ACK. */
    MISSION_CLEAR_WAIT_ACK,
    /** Send wp list: MISSION_COUNT sent, waiting for the first MISSION_REQUEST(_INT) (ArduCopter 4.7: the former). */
    MISSION_UPLOAD_WAIT_REQUEST,
    /** Send wp list: answering each request with MISSION_ITEM_INT, waiting for the next or the final MISSION_ACK. */
    MISSION_UPLOAD_SENDING_ITEMS,
    /** Get wp list: MISSION_REQUEST_LIST sent, waiting for MISSION_COUNT. */
    MISSION_DOWNLOAD_WAIT_COUNT,
    /** Get wp list: MISSION_REQUEST_INT(seq) sent, waiting for that MISSION_ITEM_INT (or a legacy MISSION_ITEM). */
    MISSION_DOWNLOAD_WAIT_ITEM,
    /** Heartbeats stopped or the socket closed: everything pending failed; reconnecting. */
    LINK_LOST,
    /** Closed for good. */
    CLOSED;

    /** True in the states where a request is in flight. */
    public boolean busy() {
        return this != CONNECTING && this != IDLE && this != LINK_LOST && this != CLOSED;
    }

    /** Whether the state machine may go from this state to {@code next}; the one table of legal moves. */
    public boolean canGo(ControllerState next) {
        if (next == CLOSED) {
            return this != CLOSED;
        }
        if (next == LINK_LOST) {
            return this != CLOSED && this != LINK_LOST;
        }
        return switch (this) {
            case CONNECTING, LINK_LOST -> next == IDLE || next == CONNECTING;
            case IDLE -> next.busy();
            case MISSION_UPLOAD_WAIT_REQUEST -> next == MISSION_UPLOAD_SENDING_ITEMS || next == IDLE;
            case MISSION_UPLOAD_SENDING_ITEMS -> next == IDLE;
            case MISSION_DOWNLOAD_WAIT_COUNT -> next == MISSION_DOWNLOAD_WAIT_ITEM || next == IDLE;
            case MISSION_DOWNLOAD_WAIT_ITEM -> next == IDLE;
            case CLOSED -> false;
            default -> next == IDLE;
        };
    }
}
