package org.ardusim.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.OptionalInt;
import java.util.Set;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.LongSupplier;
import org.ardusim.experiment.remote.CommandTicket;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.experiment.remote.ControlCommand;
import org.ardusim.experiment.remote.HeardUav;
import org.ardusim.experiment.remote.UavStatus;
import org.ardusim.experiment.remote.CompanionRules;

/**
 * The headless PC companion: prints a line when a UAV is first heard, changes state, goes silent or is heard
 * again; reads commands from its input ({@value #HELP}); asks before every emergency (unless told not to); prints
 * each command's acknowledgements when they are all in or the wait ends. Optionally runs a test by itself: SETUP
 * once enough UAVs wait for it, START once the swarm is ready, and exits once the swarm has ended.
 *
 * <p>Threads: {@link #run} polls the station and handles commands on the caller's thread; one daemon reader
 * ({@code companion-stdin}) turns the input into lines and ends at its end (it may outlive {@link #run} blocked
 * on a terminal's standard input, which a daemon thread does not keep alive).
 */
final class CompanionConsole {
    static final String HELP = "commands: list, setup, start, land [ID|all], rtl [ID|all], recover [ID|all], quit";
    /** A swarm member silent this long after START is given up on by {@code --exit-when-ended}. */
    static final double ENDED_SILENCE_S = 15;
    private static final long POLL_MS = 100;
    private static final String EOF = new String("EOF"); // identity sentinel

    /**
     * What the console does by itself.
     *
     * @param setupWhen       send SETUP once this many UAVs are heard and all wait for it (0: never)
     * @param startAfterSetup send START once every swarm member is READY_TO_START
     * @param exitWhenEnded   return once every swarm member is ENDED (0) or silent 15 s after START (1)
     * @param yes             no confirmation before emergencies
     */
    record Automation(int setupWhen, boolean startAfterSetup, boolean exitWhenEnded, boolean yes) {
        static final Automation NONE = new Automation(0, false, false, false);
    }

    private record Pending(CommandTicket ticket, long sentNanos) {
    }

    private final CompanionStation station;
    private final InputStream in;
    private final PrintStream out;
    private final Automation auto;
    private final LongSupplier nanoTime;
    private final BlockingQueue<String> lines = new LinkedBlockingQueue<>();
    private final Map<Integer, String> lastState = new HashMap<>();
    private final Set<Integer> silent = new HashSet<>();
    private final List<Pending> pending = new ArrayList<>();
    private Set<Integer> swarm;
    private boolean setupSentByRule;
    private boolean startSentByRule;
    private long startNanos = -1;

    CompanionConsole(CompanionStation station, InputStream in, PrintStream out, Automation auto) {
        this(station, in, out, auto, System::nanoTime);
    }

    CompanionConsole(CompanionStation station, InputStream in, PrintStream out, Automation auto,
            LongSupplier nanoTime) {
        this.station = station;
        this.in = in;
        this.out = out;
        this.auto = auto;
        this.nanoTime = nanoTime;
    }

    /**
     * Runs until {@code quit}, the end of the input (unless {@code exitWhenEnded} waits for the swarm) or the swarm's
     * end; returns the exit code (0, or 1 when {@code exitWhenEnded} saw a member fall silent instead of ending).
     */
    int run() throws InterruptedException {
        Thread reader = new Thread(this::readLines, "companion-stdin");
        reader.setDaemon(true);
        reader.start();
        while (true) {
            String line = lines.poll(POLL_MS, TimeUnit.MILLISECONDS);
            long now = nanoTime.getAsLong();
            List<HeardUav> uavs = station.uavs();
            reportChanges(uavs, now);
            reportAcknowledgements(now, false);
            Integer exit = automate(uavs, now);
            if (exit != null) {
                finish();
                return exit;
            }
            if (line == EOF) {
                if (!auto.exitWhenEnded()) {
                    finish();
                    return 0;
                }
            } else if (line != null && !handle(line, uavs)) {
                finish();
                return 0;
            }
        }
    }

    private void readLines() {
        try (BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8))) {
            for (String l = r.readLine(); l != null; l = r.readLine()) {
                lines.add(l);
            }
        } catch (IOException e) {
            // the input is gone: treated as its end
        } finally {
            lines.add(EOF);
        }
    }

    /** Waits for the acknowledgements still due (the station stops resending when it closes). */
    private void finish() throws InterruptedException {
        for (Pending p : pending) {
            long left = CompanionRules.ACK_WAIT.toNanos() - (nanoTime.getAsLong() - p.sentNanos());
            if (left > 0) {
                p.ticket().awaitComplete(java.time.Duration.ofNanos(left));
            }
        }
        reportAcknowledgements(nanoTime.getAsLong(), true);
        out.flush();
    }

    // ---- what the station heard ---------------------------------------------------------------------------

    private void reportChanges(List<HeardUav> uavs, long now) {
        for (HeardUav u : uavs) {
            UavStatus s = u.status();
            String before = lastState.put(s.uavId(), s.state());
            if (before == null) {
                out.println("UAV " + s.uavId() + " heard from " + u.from().getHostAddress() + ": " + s.state());
            } else if (!before.equals(s.state())) {
                out.println("UAV " + s.uavId() + ": " + before + " -> " + s.state());
            }
            boolean present = CompanionRules.present(u, now);
            if (!present && silent.add(s.uavId())) {
                out.println("UAV " + s.uavId() + ": silent for " + String.format(Locale.ROOT, "%.0f",
                        u.secondsSinceSeen(now)) + " s (last " + s.state() + ")");
            } else if (present && silent.remove(s.uavId())) {
                out.println("UAV " + s.uavId() + ": heard again, " + s.state());
            }
        }
    }

    private void reportAcknowledgements(long now, boolean all) {
        for (Iterator<Pending> it = pending.iterator(); it.hasNext();) {
            Pending p = it.next();
            if (all || p.ticket().complete() || now - p.sentNanos() >= CompanionRules.ACK_WAIT.toNanos()) {
                out.println(CompanionRules.acknowledgements(p.ticket()));
                it.remove();
            }
        }
    }

    // ---- running a test by itself -------------------------------------------------------------------------

    private Integer automate(List<HeardUav> uavs, long now) {
        if (auto.setupWhen() > 0 && !setupSentByRule
                && CompanionRules.present(uavs, now).size() >= auto.setupWhen()
                && CompanionRules.setupAllowed(uavs, now)) {
            setupSentByRule = true;
            out.println("--setup-when " + auto.setupWhen() + ": " + CompanionRules.present(uavs, now).size()
                    + " UAVs wait for setup");
            send(ControlCommand.SETUP, OptionalInt.empty());
        }
        if (auto.startAfterSetup() && swarm != null && !startSentByRule && allOfSwarm(uavs,
                CompanionRules.READY_TO_START)) {
            startSentByRule = true;
            out.println("--start-after-setup: the swarm is ready");
            send(ControlCommand.START, OptionalInt.empty());
        }
        if (auto.exitWhenEnded() && swarm != null) {
            return endOfTest(uavs, now);
        }
        return null;
    }

    private boolean allOfSwarm(List<HeardUav> uavs, String state) {
        int n = 0;
        for (HeardUav u : uavs) {
            if (swarm.contains(u.status().uavId())) {
                if (!state.equals(u.status().state())) {
                    return false;
                }
                n++;
            }
        }
        return n == swarm.size();
    }

    private Integer endOfTest(List<HeardUav> uavs, long now) {
        Map<Integer, HeardUav> byId = new HashMap<>();
        uavs.forEach(u -> byId.put(u.status().uavId(), u));
        List<Integer> lost = new ArrayList<>();
        for (int id : swarm) {
            HeardUav u = byId.get(id);
            if (u != null && CompanionRules.ENDED.equals(u.status().state())) {
                continue;
            }
            boolean gaveUp = startNanos >= 0 && (now - startNanos) / 1e9 >= ENDED_SILENCE_S
                    && (u == null || u.secondsSinceSeen(now) >= ENDED_SILENCE_S);
            if (!gaveUp) {
                return null;
            }
            lost.add(id);
        }
        if (lost.isEmpty()) {
            out.println("--exit-when-ended: all " + swarm.size() + " UAVs ENDED");
            return 0;
        }
        lost.sort(null);
        out.println("--exit-when-ended: " + swarm.size() + " UAVs done; silent for " + (int) ENDED_SILENCE_S
                + " s without ENDED: UAV " + String.join(", ", lost.stream().map(String::valueOf).toList()));
        return 1;
    }

    // ---- commands -----------------------------------------------------------------------------------------

    /** Handles one line; false for quit. */
    private boolean handle(String line, List<HeardUav> uavs) throws InterruptedException {
        String[] words = line.trim().split("\\s+");
        String verb = words[0].toLowerCase(Locale.ROOT);
        if (verb.isEmpty()) {
            return true;
        }
        if (words.length > 2 || (words.length == 2 && !List.of("land", "rtl", "recover").contains(verb))) {
            out.println("unknown command '" + line.trim() + "'; " + HELP);
            return true;
        }
        switch (verb) {
            case "quit", "exit" -> {
                return false;
            }
            case "help", "?" -> out.println(HELP);
            case "list" -> printTable(uavs);
            case "setup" -> lifecycle(ControlCommand.SETUP, uavs);
            case "start" -> lifecycle(ControlCommand.START, uavs);
            case "land" -> emergency(ControlCommand.LAND, words, uavs);
            case "rtl" -> emergency(ControlCommand.RTL, words, uavs);
            case "recover" -> emergency(ControlCommand.RECOVER_CONTROL, words, uavs);
            default -> out.println("unknown command '" + line.trim() + "'; " + HELP);
        }
        return true;
    }

    private void lifecycle(ControlCommand c, List<HeardUav> uavs) {
        String why = CompanionRules.whyNot(c, uavs, nanoTime.getAsLong());
        if (!why.isEmpty()) {
            out.println(c.name().toLowerCase(Locale.ROOT) + ": not sent: " + why);
            return;
        }
        send(c, OptionalInt.empty());
    }

    private void emergency(ControlCommand c, String[] words, List<HeardUav> uavs) throws InterruptedException {
        String verb = words[0].toLowerCase(Locale.ROOT);
        OptionalInt target = OptionalInt.empty();
        if (words.length == 2 && !words[1].equalsIgnoreCase("all")) {
            try {
                target = OptionalInt.of(Integer.parseInt(words[1]));
            } catch (NumberFormatException e) {
                out.println(verb + ": '" + words[1] + "' is not a UAV id; " + HELP);
                return;
            }
        }
        if (uavs.isEmpty()) {
            out.println(verb + ": not sent: no UAV heard");
            return;
        }
        if (target.isPresent()) {
            int id = target.getAsInt();
            if (uavs.stream().noneMatch(u -> u.status().uavId() == id)) {
                out.println(verb + ": not sent: UAV " + id + " is not heard");
                return;
            }
        }
        if (!auto.yes()) {
            out.println(CompanionRules.question(c, target, uavs.size()));
            out.flush();
            String answer = lines.take();
            if (answer == EOF) {
                lines.add(EOF);
            }
            String a = answer == EOF ? "" : answer.trim().toLowerCase(Locale.ROOT);
            if (!a.equals("yes") && !a.equals("y")) {
                out.println(CompanionRules.name(c) + ": not sent");
                return;
            }
        }
        send(c, target);
    }

    private void send(ControlCommand c, OptionalInt target) {
        try {
            CommandTicket t = station.send(c, target);
            long now = nanoTime.getAsLong();
            pending.add(new Pending(t, now));
            if (c == ControlCommand.SETUP) {
                swarm = Set.copyOf(t.targets());
            } else if (c == ControlCommand.START) {
                startNanos = now;
            }
            out.println(CompanionRules.sent(t));
        } catch (IllegalStateException e) {
            out.println(c.name().toLowerCase(Locale.ROOT) + ": not sent: " + e.getMessage());
        }
    }

    private void printTable(List<HeardUav> uavs) {
        if (uavs.isEmpty()) {
            out.println("no UAV heard yet");
            return;
        }
        long now = nanoTime.getAsLong();
        out.println(String.format(Locale.ROOT, "%5s  %-16s  %-9s  %-5s  %11s  %12s  %7s  %6s  %-16s  %s", "UAV",
                "state", "mode", "armed", "latitude", "longitude", "alt m", "batt %", "protocol state", "seen s"));
        for (HeardUav u : uavs) {
            UavStatus s = u.status();
            out.println(String.format(Locale.ROOT, "%5d  %-16s  %-9s  %-5s  %11s  %12s  %7s  %6s  %-16s  %.1f%s",
                    s.uavId(), s.state(), dash(s.mode()), s.armed() ? "yes" : "no", num(s.latDeg(), 7),
                    num(s.lonDeg(), 7), num(s.altRelM(), 1), s.batteryPercent() < 0 ? "-" : num(s.batteryPercent(), 0),
                    dash(s.protocolState()), u.secondsSinceSeen(now),
                    CompanionRules.present(u, now) ? "" : " (silent)"));
        }
    }

    private static String dash(String s) {
        return s == null || s.isEmpty() ? "-" : s;
    }

    private static String num(double v, int decimals) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%." + decimals + "f", v) : "-";
    }
}
