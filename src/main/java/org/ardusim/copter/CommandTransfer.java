package org.ardusim.copter;

import java.util.Arrays;
import org.ardusim.link.EventLoop;
import org.ardusim.mavlink.MavResult;
import org.ardusim.mavlink.messages.CommandAck;
import org.ardusim.mavlink.messages.CommandInt;
import org.ardusim.mavlink.messages.CommandLong;

/**
 * The simple-command sub-protocol (MAVLink command service, after MAVSDK's command sender): COMMAND_LONG until its
 * COMMAND_ACK, resent with {@code confirmation} + 1 on each timeout; IN_PROGRESS waits three timeouts more without
 * resending. A command with a position goes as COMMAND_INT (latitude and longitude in 1e-7 degree and a frame:
 * ArduPilot would multiply COMMAND_LONG's float params 5 and 6 by 1e7 in float, some 0.2 m off). A refusal
 * carries the vehicle's STATUSTEXT; ArduPilot queues its texts and sends the ACK first, so a refusal without a
 * text yet waits a quarter timeout for one (still in COMMAND_WAIT_ACK).
 */
final class CommandTransfer extends Transfer {
    private final long timeoutNanos;
    private final int retries;

    CommandTransfer(EventLoop loop, Host host, ControllerConfig cfg) {
        super(loop, host);
        this.timeoutNanos = cfg.commandTimeout().toNanos();
        this.retries = cfg.commandRetries();
    }

    /** A command of up to 7 params (missing ones 0), named {@code name} in messages. */
    Command command(String name, int command, float... params) {
        return new Command(name, command, Arrays.copyOf(params, 7), -1, 0, 0);
    }

    /** A command with a position, as COMMAND_INT: params 1..4, then {@code frame}, degrees × 1e7 and z. */
    Command commandInt(String name, int command, int frame, float p1, float p2, float p3, float p4, int latE7,
                       int lonE7, float z) {
        return new Command(name, command, new float[] {p1, p2, p3, p4, 0, 0, z}, frame, latE7, lonE7);
    }

    /** A COMMAND_ACK; true when the running command was waiting for it. */
    boolean processCommandAck(CommandAck a) {
        return running() instanceof Command c && c.processCommandAck(a);
    }

    /** A STATUSTEXT arrived (the reason a refusal may still be waiting for). */
    void processStatusText() {
        if (running() instanceof Command c) {
            c.processStatusText();
        }
    }

    /** One COMMAND_LONG until its COMMAND_ACK. */
    final class Command extends WorkItem {
        final int command;
        private final float[] p;
        /** COMMAND_INT frame, or -1 for COMMAND_LONG. */
        private final int frame;
        private final int x;
        private final int y;
        /** Refused by an ACK that came before the vehicle's reason. */
        private CommandResult refusal;

        Command(String name, int command, float[] params, int frame, int x, int y) {
            super(name);
            this.command = command;
            this.p = params;
            this.frame = frame;
            this.x = x;
            this.y = y;
        }

        @Override
        void start() {
            enter(ControllerState.COMMAND_WAIT_ACK);
            sendCommand();
            armTimer(this, timeoutNanos);
        }

        private void sendCommand() {
            if (frame >= 0) {
                send(new CommandInt(host.targetSystem(), host.targetComponent(), frame, command, 0, 0, p[0], p[1],
                        p[2], p[3], x, y, p[6]));
                return;
            }
            send(new CommandLong(host.targetSystem(), host.targetComponent(), command, Math.min(255, attempts), p[0],
                    p[1], p[2], p[3], p[4], p[5], p[6]));
        }

        boolean processCommandAck(CommandAck a) {
            if (a.command() != command || refusal != null) {
                return false;
            }
            if (a.result() == MavResult.ACCEPTED) {
                finish(CommandResult.success());
                return true;
            }
            if (a.result() == MavResult.IN_PROGRESS) {
                armTimer(this, 3 * timeoutNanos);
                return true;
            }
            CommandResult.Status st = switch (a.result()) {
                case MavResult.TEMPORARILY_REJECTED -> CommandResult.Status.BUSY;
                case MavResult.DENIED -> CommandResult.Status.DENIED;
                case MavResult.UNSUPPORTED -> CommandResult.Status.UNSUPPORTED;
                case MavResult.CANCELLED -> CommandResult.Status.CANCELLED;
                default -> CommandResult.Status.FAILED;
            };
            String why = host.vehicleTexts();
            String plain = CommandNames.of(command) + " " + MavResult.name(a.result()) + " by " + host.who();
            if (why != null || st == CommandResult.Status.UNSUPPORTED) {
                finish(CommandResult.of(st, why != null ? why : plain));
            } else {
                refusal = CommandResult.of(st, plain);
                armTimer(this, timeoutNanos / 4);
            }
            return true;
        }

        void processStatusText() {
            String why = host.vehicleTexts();
            if (refusal != null && why != null) {
                finish(CommandResult.of(refusal.status(), why));
            }
        }

        @Override
        void processTimeout() {
            if (refusal != null) {
                finish(refusal); // the vehicle gave no reason
            } else if (!exhausted(retries, "COMMAND_ACK")) {
                sendCommand();
                armTimer(this, timeoutNanos);
            }
        }
    }
}
