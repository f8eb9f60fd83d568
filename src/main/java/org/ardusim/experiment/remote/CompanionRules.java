package org.ardusim.experiment.remote;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.OptionalInt;
import java.util.TreeSet;

/**
 * What the PC companion's two faces (the window and the headless console) agree on, without Swing: which UAVs
 * count as present, when Setup and Start make sense, how an acknowledgement reads, and what each emergency
 * confirmation says. Pure functions of what the station heard and the time given.
 */
public final class CompanionRules {
    /** The real UAV runner's states, as its status beacons name them. */
    public static final String WAITING_SETUP = "WAITING_SETUP";
    public static final String READY_TO_START = "READY_TO_START";
    public static final String ENDED = "ENDED";

    /** A UAV not heard for longer than this is shown as silent (greyed) and left out of the state rule. */
    public static final double SILENT_AFTER_S = CompanionStation.SWARM_WINDOW_S;

    /**
     * How long the views wait for a command's acknowledgements before saying who did not answer: as long as the
     * station takes them (its resend window and grace).
     */
    public static final java.time.Duration ACK_WAIT = java.time.Duration.ofMillis(
            CompanionStation.RESEND_WINDOW_MS + CompanionStation.ACK_GRACE_MS);

    private CompanionRules() {
    }

    /** Whether {@code u} was heard within {@link #SILENT_AFTER_S} of {@code nowNanos}. */
    public static boolean present(HeardUav u, long nowNanos) {
        return u.secondsSinceSeen(nowNanos) <= SILENT_AFTER_S;
    }

    /** The UAVs heard recently (the ones SETUP would name). */
    public static List<HeardUav> present(List<HeardUav> uavs, long nowNanos) {
        List<HeardUav> out = new ArrayList<>();
        for (HeardUav u : uavs) {
            if (present(u, nowNanos)) {
                out.add(u);
            }
        }
        return out;
    }

    /** Setup makes sense when at least one UAV is present and every present one is {@value #WAITING_SETUP}. */
    public static boolean setupAllowed(List<HeardUav> uavs, long nowNanos) {
        return allIn(present(uavs, nowNanos), WAITING_SETUP);
    }

    /** Start makes sense when at least one UAV is present and every present one is {@value #READY_TO_START}. */
    public static boolean startAllowed(List<HeardUav> uavs, long nowNanos) {
        return allIn(present(uavs, nowNanos), READY_TO_START);
    }

    private static boolean allIn(List<HeardUav> uavs, String state) {
        return !uavs.isEmpty() && uavs.stream().allMatch(u -> state.equals(u.status().state()));
    }

    /** Why Setup (or Start) is not possible now, one line; empty when it is. */
    public static String whyNot(ControlCommand command, List<HeardUav> uavs, long nowNanos) {
        String state = command == ControlCommand.SETUP ? WAITING_SETUP : READY_TO_START;
        List<HeardUav> present = present(uavs, nowNanos);
        if (present.isEmpty()) {
            return "no UAV heard in the last " + fmt(SILENT_AFTER_S) + " s";
        }
        List<String> others = new ArrayList<>();
        for (HeardUav u : present) {
            if (!state.equals(u.status().state())) {
                others.add("UAV " + u.status().uavId() + " is " + u.status().state());
            }
        }
        return others.isEmpty() ? "" : "not every UAV is " + state + ": " + String.join(", ", others);
    }

    /** The command's name as the views print it (SETUP, START, LAND, RTL, RECOVER CONTROL). */
    public static String name(ControlCommand c) {
        return c == ControlCommand.RECOVER_CONTROL ? "RECOVER CONTROL" : c.name();
    }

    /** Whom a command goes to, in words: "UAV 7" or "all 3 UAVs" (or "the UAV" when only one is heard). */
    public static String whom(OptionalInt target, int heard) {
        if (target.isPresent()) {
            return "UAV " + target.getAsInt();
        }
        return heard == 1 ? "the only UAV heard" : "all " + heard + " UAVs";
    }

    /** "SETUP: sent to all 3 UAVs, waiting for acknowledgements". */
    public static String sent(CommandTicket t) {
        return name(t.command()) + ": sent to " + targets(t) + ", waiting for acknowledgement";
    }

    private static String targets(CommandTicket t) {
        TreeSet<Integer> ids = new TreeSet<>(t.targets());
        if (ids.size() == 1) {
            return "UAV " + ids.first();
        }
        return ids.size() + " UAVs";
    }

    /**
     * The acknowledgement line of a ticket: "START: acknowledged by 3 of 3", "LAND: acknowledged by 1 of 2; no
     * answer from UAV 12", with each UAV that refused named with its reason.
     */
    public static String acknowledgements(CommandTicket t) {
        Map<Integer, String> acks = t.acknowledged();
        TreeSet<Integer> targets = new TreeSet<>(t.targets());
        StringBuilder b = new StringBuilder(name(t.command())).append(": acknowledged by ");
        long answered = targets.stream().filter(acks::containsKey).count();
        b.append(answered).append(" of ").append(targets.size());
        List<Integer> silent = targets.stream().filter(id -> !acks.containsKey(id)).toList();
        if (!silent.isEmpty()) {
            b.append("; no answer from ").append(silent.size() == 1 ? "UAV " : "UAVs ")
                    .append(String.join(", ", silent.stream().map(String::valueOf).toList()));
        }
        for (Integer id : targets) {
            String text = acks.get(id);
            if (text != null && text.toLowerCase(Locale.ROOT).startsWith("refused")) {
                b.append("; UAV ").append(id).append(' ').append(text);
            }
        }
        return b.toString();
    }

    /** The console's question before an emergency: "Land UAV 7? [yes/N]". */
    public static String question(ControlCommand c, OptionalInt target, int heard) {
        String whom = whom(target, heard);
        return switch (c) {
            case LAND -> "Land " + whom + "?";
            case RTL -> "Return " + whom + " to launch (RTL)?";
            case RECOVER_CONTROL -> "Recover control of " + whom + " (release RC overrides)?";
            default -> "Send " + name(c) + " to " + whom + "?";
        } + " [yes/N]";
    }

    /** The window's confirmation title: "Land UAV 7". */
    public static String confirmTitle(ControlCommand c, OptionalInt target, int heard) {
        String whom = whom(target, heard);
        return switch (c) {
            case LAND -> "Land " + whom;
            case RTL -> "RTL " + whom;
            case RECOVER_CONTROL -> "Recover control of " + whom;
            default -> name(c) + " " + whom;
        };
    }

    /** The window's confirmation: what happens, and to whom. */
    public static String confirmMessage(ControlCommand c, OptionalInt target, int heard) {
        boolean one = target.isPresent() || heard == 1;
        String whom = whom(target, heard);
        String its = one ? "Its protocol is stopped" : "Their protocols are stopped";
        return switch (c) {
            case LAND -> "Land " + whom + " now? " + its + " and " + (one ? "it lands where it is." :
                    "each lands where it is.");
            case RTL -> "Send " + whom + " home (RTL) now? " + its + " and " + (one ? "it returns" : "each returns")
                    + " to its launch point.";
            case RECOVER_CONTROL -> "Recover control of " + whom + " now? " + its + " and " + (one ? "its" :
                    "their") + " RC overrides are released: the pilot's transmitter flies " + (one ? "it." :
                    "them.");
            default -> "Send " + name(c) + " to " + whom + " now?";
        };
    }

    static String fmt(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.format(Locale.ROOT, "%.1f", v);
    }
}
