package org.ardusim.experiment;

import java.io.IOException;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Controller;
import org.ardusim.copter.ControllerConfig;
import org.ardusim.copter.Telemetry;
import org.ardusim.experiment.config.ConfigKeys;
import org.ardusim.experiment.config.ExperimentConfig;
import org.ardusim.experiment.output.Outcome;
import org.ardusim.experiment.output.PathSample;
import org.ardusim.experiment.output.RadioStatistics;
import org.ardusim.experiment.output.ResultsFolder;
import org.ardusim.experiment.output.ResultsWriter;
import org.ardusim.experiment.output.RunSummary;
import org.ardusim.experiment.output.UavResult;
import org.ardusim.link.NioLoop;
import org.ardusim.link.SerialLink;
import org.ardusim.mission.Mission;
import org.ardusim.mission.MissionFiles;
import org.ardusim.mission.MissionFormatException;
import org.ardusim.protocol.Clock;
import org.ardusim.protocol.ExperimentInfo;
import org.ardusim.protocol.Protocol;
import org.ardusim.protocol.ProtocolThreads;
import org.ardusim.protocol.Protocols;
import org.ardusim.protocol.UavContext;
import org.ardusim.radio.Radio;
import org.ardusim.radio.RadioFactory;
import org.ardusim.radio.UdpRadio;
import org.ardusim.radio.UdpRadioConfig;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One real UAV's experiment: the Controller over a serial port to the flight controller, the radio over UDP
 * broadcast, the protocol's lifecycle for this one UAV (configure, initialize, setup, start, end condition), and
 * the results folder at the end, written by the same {@link ResultsWriter} as the simulator's. No fleet, no
 * simulated medium, no GUI; real time (speed-up 1).
 *
 * <p>Threads: the caller's thread runs {@link #run()} (preparation, then the supervisor loop sampling the
 * telemetry at {@code output.pathSampleRateHz}); one link loop and the serial link's reader and writer; the UDP
 * radio's receiver; the protocol's threads (a {@link ProtocolThreads} this runner stops). {@link #stop} may be
 * called from any thread (the Ctrl-C hook): the protocol is stopped, the port closed, results marked INTERRUPTED.
 *
 * <p>The local view: as in the original ArduSim on a real multicopter, the protocol instance on a UAV sees a
 * one-UAV experiment ({@code uavCount} 1, this UAV at slot {@link #SLOT}, its own mission only), so end
 * conditions over "every UAV" mean this UAV. Its real id (configured or from the MAC address) goes into every
 * radio datagram, the log and the results (path CSV, summary). Protocols that must tell UAVs apart by id across
 * the swarm (follow-me's master) need the SPI's own-id seam that comes with the companion work (issue 9).
 */
public final class RealUavRunner {
    private static final Logger LOG = LoggerFactory.getLogger(RealUavRunner.class);
    private static final Duration READY_TIMEOUT = Duration.ofSeconds(60);
    private static final Duration THREAD_STOP_DEADLINE = Duration.ofSeconds(5);

    /** This UAV's slot in the protocol's one-UAV view. */
    public static final int SLOT = 0;

    private final RealUavConfig config;
    private final ExperimentConfig experiment;
    private final RealUavStartSignal signal;
    private final CountDownLatch stopRequested = new CountDownLatch(1);
    private final CountDownLatch finished = new CountDownLatch(1);
    private final RunLogCapture runLog = new RunLogCapture();
    private volatile String stopReason = "stopped";
    private volatile RealUavState state = RealUavState.PREPARING;

    /** Where the run is; logged at each change. */
    public enum RealUavState { PREPARING, CONNECTING, CONFIGURED, SETUP, TEST_IN_PROGRESS, WRITING_RESULTS, ENDED }

    public RealUavRunner(RealUavConfig config, RealUavStartSignal signal) {
        this.config = config;
        this.experiment = config.experiment();
        this.signal = signal;
    }

    /** Asks the run to end (thread-safe); its results are then marked INTERRUPTED. */
    public void stop(String reason) {
        stopReason = reason;
        stopRequested.countDown();
    }

    /** Waits for {@link #run()} to return, e.g. in a shutdown hook after {@link #stop}. */
    public boolean awaitFinished(Duration timeout) throws InterruptedException {
        return finished.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    public RealUavState state() {
        return state;
    }

    /**
     * Runs this UAV's experiment to its end.
     *
     * @throws ExperimentException when it cannot start (one line: bad protocol, missing mission, serial port,
     *     broadcast address); no results folder is written then
     */
    public RunResult run() throws ExperimentException {
        runLog.attach();
        try {
            return runAttached();
        } finally {
            moveTo(RealUavState.ENDED);
            runLog.detach();
            finished.countDown();
        }
    }

    private record Plan(int uavId, int uavCount, Protocol protocol, List<Mission> missions, InetAddress broadcast,
            ExperimentInfo info, ExperimentConfig effective) {
    }

    private Plan prepare() throws ExperimentException {
        InetAddress broadcast;
        int uavId;
        try {
            broadcast = config.broadcastAddress();
            uavId = config.resolvedUavId();
        } catch (IllegalArgumentException e) {
            throw new ExperimentException(e.getMessage());
        }
        int count = 1;   // the local view: see the class comment
        Protocol protocol;
        try {
            protocol = Protocols.byName(experiment.protocol().name());
            protocol.configure(experiment.protocolOptions());
        } catch (IllegalArgumentException e) {
            throw new ExperimentException("protocol " + experiment.protocol().name() + ": " + e.getMessage());
        }
        Optional<Mission> mine = loadMission(uavId);
        if (mine.isEmpty() && protocol.needsMissions()) {
            throw new ExperimentException("protocol " + protocol.name() + " needs a mission: set missions.path "
                    + "(--missions FILE), a .waypoints file beside the jar or in the configuration");
        }
        List<Mission> missions = mine.map(List::of).orElse(List.of());
        var home = experiment.home();
        double originLat = mine.map(m -> m.home().latDeg()).orElse(home.latDeg());
        double originLon = mine.map(m -> m.home().lonDeg()).orElse(home.lonDeg());
        ExperimentInfo info = new ExperimentInfo(count, originLat, originLon, missions, experiment.missionOptions(),
                experiment.simulation().seed(), 1.0);
        ExperimentConfig effective = experiment;
        return new Plan(uavId, count, protocol, mine.map(List::of).orElse(List.of()), broadcast, info, effective);
    }

    /** This UAV's mission: the file (or folder entry {@code uavId}, else its only one), looked for beside the jar too. */
    private Optional<Mission> loadMission(int uavId) throws ExperimentException {
        String text = experiment.missions().path();
        if (text == null || text.isBlank()) {
            return Optional.empty();
        }
        Path path = Path.of(text);
        if (!path.isAbsolute() && !Files.exists(path)) {
            Optional<Path> jarDir = jarDirectory();
            if (jarDir.isPresent() && Files.exists(jarDir.get().resolve(text))) {
                path = jarDir.get().resolve(text);
            }
        }
        List<Mission> all;
        try {
            all = MissionFiles.load(path);
        } catch (MissionFormatException e) {
            throw new ExperimentException(e.getMessage());
        } catch (NoSuchFileException e) {
            throw new ExperimentException("missions.path: no such file or folder: " + text
                    + " (looked in the working directory and beside the jar)");
        } catch (IOException e) {
            throw new ExperimentException("missions.path: cannot read " + text + ": " + e.getMessage());
        }
        if (all.isEmpty()) {
            throw new ExperimentException("missions.path: no mission in " + text);
        }
        if (all.size() == 1) {
            return Optional.of(all.get(0));
        }
        if (uavId >= all.size()) {
            throw new ExperimentException("missions.path: " + text + " holds " + all.size() + " missions, none for "
                    + "UAV " + uavId + " (the mission of UAV i is the i-th, from 0)");
        }
        return Optional.of(all.get(uavId));
    }

    /** The folder holding the running jar, when run from one. */
    static Optional<Path> jarDirectory() {
        try {
            var src = RealUavRunner.class.getProtectionDomain().getCodeSource();
            if (src == null) {
                return Optional.empty();
            }
            Path p = Path.of(src.getLocation().toURI());
            return Files.isRegularFile(p) ? Optional.ofNullable(p.getParent()) : Optional.empty();
        } catch (java.net.URISyntaxException | RuntimeException e) {
            return Optional.empty();
        }
    }

    private RunResult runAttached() throws ExperimentException {
        Instant startedAt = Instant.now();
        Plan plan = prepare();
        int id = plan.uavId();
        moveTo(RealUavState.CONNECTING);
        log("UAV " + id + ", protocol " + plan.protocol().name() + ", serial "
                + config.serialPort() + " at " + config.baud() + " baud, radio "
                + plan.broadcast().getHostAddress() + ":" + config.radioPort());
        NioLoop loop = null;
        SerialLink link = null;
        Controller controller = null;
        Radio radio = null;
        ProtocolThreads threads = new ProtocolThreads();
        try {
            loop = new NioLoop("ardusim-serial-link");
            link = new SerialLink(loop, config.serialPort(), config.baud());
            try {
                link.openPort();
            } catch (SerialLink.SerialPortException e) {
                throw new ExperimentException(e.getMessage());
            }
            ControllerConfig cc = ControllerConfig.defaults(id).withOrigin(plan.info().originLatDeg(),
                    plan.info().originLonDeg());
            controller = new Controller(link, cc).start();
            if (!await(controller.readyAsync(), READY_TIMEOUT, "flight controller on " + config.serialPort()
                    + ": no heartbeat and position within " + READY_TIMEOUT.toSeconds() + " s (wiring, baud rate, "
                    + "SERIAL2_PROTOCOL?)")) {
                return notStarted("interrupted while connecting to the flight controller");
            }
            if (experiment.isExplicit(ConfigKeys.UAVS_FLIGHT_SPEED.name())) {
                CompletableFuture<CommandResult> f = controller.setParamAsync("WPNAV_SPEED",
                        experiment.uavs().flightSpeedMps() * 100);
                if (!await(f, Duration.ofSeconds(10), "setting WPNAV_SPEED")) {
                    return notStarted("interrupted while configuring the flight controller");
                }
                if (!f.join().ok()) {
                    throw new ExperimentException("UAV " + id + ": setting WPNAV_SPEED failed: " + f.join());
                }
            }
            try {
                radio = RadioFactory.udp(UdpRadioConfig.of(id, plan.broadcast()).withPort(config.radioPort()));
            } catch (RuntimeException e) {
                throw new ExperimentException("UDP radio on port " + config.radioPort() + ": " + oneLine(e));
            }
            moveTo(RealUavState.CONFIGURED);
            ResultsWriter writer;
            try {
                writer = new ResultsWriter(ResultsFolder.create(experiment.output().folderPath(),
                        plan.protocol().name(), java.time.Clock.systemDefaultZone()));
            } catch (IOException e) {
                throw new ExperimentException("output.folder: " + e.getMessage());
            }
            return test(plan, controller, radio, threads, writer, startedAt);
        } finally {
            threads.stopAll(THREAD_STOP_DEADLINE);
            if (radio != null) {
                quietly(radio::close, "radio");
            }
            if (controller != null) {
                quietly(controller::close, "controller");
            }
            if (link != null) {
                quietly(link::close, "serial port");
            }
            if (loop != null) {
                quietly(loop::close, "link loop");
            }
        }
    }

    private RunResult test(Plan plan, Controller controller, Radio radio, ProtocolThreads threads,
            ResultsWriter writer, Instant startedAt) {
        Protocol protocol = plan.protocol();
        int id = plan.uavId();
        Clock clock = Clock.system(1.0);
        PathRecorder recorder = new PathRecorder(1, plan.info().missions().isEmpty()
                ? experiment.home().altM() : plan.info().missions().get(0).home().altM());
        Outcome outcome;
        String reason;
        long testStart = clock.nanoTime();
        boolean testStarted = false;
        try {
            protocol.initialize(plan.info());
            UavContext context = new UavContext(protocol.name(), SLOT, plan.uavCount(), controller, radio, clock,
                    plan.info().mission(SLOT), threads);
            boolean go = true;
            if (protocol.hasSetup()) {
                log("waiting for the setup command");
                go = signal.awaitSetup(stopRequested).isPresent();
                if (go) {
                    moveTo(RealUavState.SETUP);
                    protocol.setup(context);
                }
            }
            if (go) {
                log("waiting for the start command");
                go = signal.awaitStart(stopRequested);
            }
            if (!go || stopRequested.getCount() == 0) {
                outcome = Outcome.INTERRUPTED;
                reason = stopReason + " (before the test started)";
            } else {
                moveTo(RealUavState.TEST_IN_PROGRESS);
                testStart = clock.nanoTime();
                testStarted = true;
                log("test started");
                protocol.start(context);
                String[] why = new String[1];
                outcome = supervise(protocol, controller, clock, testStart, recorder, why);
                reason = why[0];
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            outcome = Outcome.INTERRUPTED;
            reason = "interrupted";
        } catch (RuntimeException e) {
            LOG.error("UAV {}: experiment failed", id, e);
            outcome = Outcome.FAILED;
            reason = "protocol " + protocol.name() + " failed: " + oneLine(e);
        }
        double testDurationS = testStarted ? (clock.nanoTime() - testStart) / 1e9 : 0;
        log("test ended: " + outcome + " — " + reason);
        List<String> alive = threads.stopAll(THREAD_STOP_DEADLINE);
        if (!alive.isEmpty()) {
            log("protocol threads that did not stop: " + alive);
        }
        moveTo(RealUavState.WRITING_RESULTS);
        return writeResults(plan, radio, writer, recorder, outcome, reason, startedAt, testDurationS);
    }

    private Outcome supervise(Protocol protocol, Controller controller, Clock clock, long testStart,
            PathRecorder recorder, String[] why) throws InterruptedException {
        double timeLimitS = experiment.simulation().timeLimitS();
        long periodNanos = (long) (1e9 / experiment.output().pathSampleRateHz());
        long next = testStart;
        while (true) {
            double t = (clock.nanoTime() - testStart) / 1e9;
            recorder.sample(0, t, controller.telemetry());
            if (protocol.isFinished()) {
                Optional<String> failure = protocol.failure();
                why[0] = failure.map(f -> "protocol " + protocol.name() + " failed: " + f).orElse("protocol finished");
                return failure.isPresent() ? Outcome.FAILED : Outcome.COMPLETED;
            }
            if (timeLimitS > 0 && t >= timeLimitS) {
                why[0] = "time limit of " + timeLimitS + " s";
                return Outcome.TIME_LIMIT;
            }
            next += periodNanos;
            long now = clock.nanoTime();
            if (next <= now) {
                next = now + periodNanos;
            }
            if (stopRequested.await(Math.max(0, next - now), TimeUnit.NANOSECONDS)) {
                why[0] = stopReason;
                return Outcome.INTERRUPTED;
            }
        }
    }

    private RunResult writeResults(Plan plan, Radio radio, ResultsWriter writer, PathRecorder recorder,
            Outcome outcome, String reason, Instant startedAt, double testDurationS) {
        Protocol protocol = plan.protocol();
        int id = plan.uavId();
        String protocolText;
        try {
            protocolText = protocol.resultsText();
        } catch (RuntimeException e) {
            protocolText = "(the protocol's results text failed: " + oneLine(e) + ")";
        }
        Map<Integer, List<PathSample>> paths = new LinkedHashMap<>();
        paths.put(id, recorder.paths().get(0));
        List<UavResult> uavs = new ArrayList<>();
        uavs.add(UavResult.of(id, paths.get(id), recorder.batteryUsedPercent(0)));
        Map<Integer, Map<String, Long>> perUav = new LinkedHashMap<>();
        perUav.put(id, ExperimentRunner.counters(radio.stats()));
        RunSummary summary = new RunSummary(protocol.name(), outcome, reason, startedAt, Instant.now(), testDurationS,
                experiment.simulation().seed(), uavs, RadioStatistics.ofPerUav(perUav), List.of(),
                protocolText == null ? "" : protocolText);
        return ExperimentRunner.writeResults(writer, summary, plan.effective(), plan.missions(), paths, protocol,
                runLog, this::log);
    }

    private RunResult notStarted(String why) {
        log(why + ": no results written");
        return new RunResult(Outcome.INTERRUPTED, stopReason + " (" + why + ")", Optional.empty(), Optional.empty());
    }

    /** Waits for {@code f}, a stop, or the timeout (then ExperimentException with {@code timeoutMessage}). */
    private boolean await(CompletableFuture<?> f, Duration timeout, String timeoutMessage) throws ExperimentException {
        long deadline = System.nanoTime() + timeout.toNanos();
        while (true) {
            try {
                f.get(100, TimeUnit.MILLISECONDS);
                return true;
            } catch (TimeoutException e) {
                if (stopRequested.getCount() == 0) {
                    return false;
                }
                if (System.nanoTime() > deadline) {
                    throw new ExperimentException(timeoutMessage);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return false;
            } catch (ExecutionException e) {
                throw new ExperimentException(timeoutMessage + ": " + oneLine(e.getCause()));
            }
        }
    }

    private void moveTo(RealUavState s) {
        if (state != s) {
            LOG.debug("real UAV: {} -> {}", state, s);
            state = s;
        }
    }

    private void log(String line) {
        if (LOG.isInfoEnabled()) {
            LOG.info(line);
        } else {
            runLog.add(line);
        }
    }

    private static void quietly(Runnable r, String what) {
        try {
            r.run();
        } catch (RuntimeException e) {
            LOG.warn("closing {}: {}", what, e.toString());
        }
    }

    static String oneLine(Throwable e) {
        return ExperimentRunner.oneLine(e);
    }

    /** For tests: the UDP port a {@link UdpRadio} bound. */
    static int localPort(Radio r) {
        return r instanceof UdpRadio u ? u.localPort() : -1;
    }
}
