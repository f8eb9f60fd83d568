package org.ardusim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.spi.ToolProvider;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The launcher, {@code scripts/ardusim}, on the jar {@code mvn package} has just built (so it must not build it
 * again): the README's quick-start command runs as written (in virtual time, which that command leaves out, so
 * that it takes seconds), and a protocol compiled apart into a jar of its own, examples/hello-protocol exactly as
 * its README says, runs through {@code ARDUSIM_CLASSPATH}.
 */
class LauncherIT {
    private static final Path LAUNCHER = Path.of("scripts/ardusim").toAbsolutePath();
    private static final Path JAR = Path.of("target/ardusim.jar").toAbsolutePath();
    private static final Path EXAMPLE = Path.of("examples/hello-protocol").toAbsolutePath();

    @TempDir
    Path tmp;

    @Test
    @Timeout(180)
    void theReadmesQuickStartCommandRunsOnTheJarJustBuilt() throws Exception {
        List<String> command = quickStartRunCommand();
        assertThat(command).as("the README's quick start: %s", command).startsWith("scripts/ardusim", "run");
        List<String> args = new ArrayList<>(command.subList(1, command.size()));
        args.addAll(List.of("--virtual-time", "--output", tmp.resolve("results").toString()));

        Launched r = launch(Map.of(), args);
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.err()).as("the jar is newer than the sources: no build").doesNotContain("ardusim: building");
        JsonObject summary = summaryOf(r);
        assertThat(summary.get("outcome").getAsString()).isEqualTo("COMPLETED");
        assertThat(summary.getAsJsonArray("uavs")).hasSize(10);
    }

    @Test
    @Timeout(180)
    void aProtocolInAJarOfItsOwnRunsThroughArdusimClasspath() throws Exception {
        Path jar = buildTheExampleJar();

        Launched without = launch(Map.of(), List.of("run", "--protocol", "hello", "--uavs", "3", "--virtual-time",
                "--output", tmp.resolve("without").toString()));
        assertThat(without.exit()).isEqualTo(1);
        assertThat(without.err().strip().lines()).last().asString()
                .startsWith("ardusim run: protocol.name: unknown protocol 'hello' (found: followme, loadtest, mbcap,")
                .endsWith("ARDUSIM_CLASSPATH for scripts/ardusim)");
        assertThat(tmp.resolve("without")).as("nothing written").doesNotExist();

        Launched with = launch(Map.of("ARDUSIM_CLASSPATH", jar.toString()), List.of("run", "--protocol", "hello",
                "--uavs", "3", "--virtual-time", "--output", tmp.resolve("with").toString()));
        assertThat(with.exit()).as(with.err()).isZero();
        JsonObject summary = summaryOf(with);
        assertThat(summary.get("outcome").getAsString()).isEqualTo("COMPLETED");
        assertThat(summary.get("protocolResult").getAsString()).isEqualTo("3 of 3 UAVs heard every other UAV");
        List<String> csv = Files.readAllLines(Path.of(with.out().strip()).resolve("hello.csv"));
        assertThat(csv).first().isEqualTo("uav,heard_uav,first_heard_s");
        assertThat(csv.subList(1, csv.size())).as("each UAV heard both others").hasSize(6)
                .allMatch(l -> l.matches("[0-2],[0-2],\\d+\\.\\d{3}") && l.charAt(0) != l.charAt(2));
    }

    /** Compiles the example against the jar and packs it with its META-INF/services entry, as its README does. */
    private Path buildTheExampleJar() throws IOException {
        Path classes = tmp.resolve("classes");
        List<String> sources;
        try (Stream<Path> s = Files.walk(EXAMPLE.resolve("src"))) {
            sources = s.filter(p -> p.toString().endsWith(".java")).map(Path::toString).toList();
        }
        List<String> javac = new ArrayList<>(List.of("--release", "17", "-Xlint:all", "-Werror", "-cp",
                JAR.toString(), "-d", classes.toString()));
        javac.addAll(sources);
        tool("javac", javac);
        Path jar = tmp.resolve("hello.jar");
        tool("jar", List.of("--create", "--file", jar.toString(), "-C", classes.toString(), ".", "-C",
                EXAMPLE.resolve("src").toString(), "META-INF"));
        return jar;
    }

    private static void tool(String name, List<String> args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PrintStream print = new PrintStream(out, true, StandardCharsets.UTF_8);
        int code = ToolProvider.findFirst(name).orElseThrow().run(print, print, args.toArray(String[]::new));
        assertThat(code).as("%s %s:%n%s", name, args, out.toString(StandardCharsets.UTF_8)).isZero();
    }

    /** The README's first quick-start line that runs the launcher, without its comment, split into words. */
    private static List<String> quickStartRunCommand() throws IOException {
        List<String> lines = Files.readAllLines(Path.of("README.md"));
        int start = lines.indexOf(lines.stream().filter(l -> l.startsWith("## Quick start")).findFirst()
                .orElseThrow(() -> new AssertionError("README.md has no Quick start section")));
        return lines.subList(start, lines.size()).stream().filter(l -> l.startsWith("scripts/ardusim ")).findFirst()
                .map(l -> List.of(l.replaceFirst("\\s+#.*$", "").strip().split("\\s+")))
                .orElseThrow(() -> new AssertionError("no scripts/ardusim line in the README's quick start"));
    }

    private record Launched(int exit, String out, String err) {
    }

    /** Runs the launcher from the project's folder with {@code env} added; its output in files, read at the end. */
    private Launched launch(Map<String, String> env, List<String> args) throws Exception {
        assertThat(JAR).as("mvn package builds it before the integration tests").isRegularFile();
        List<String> cmd = new ArrayList<>(List.of("bash", LAUNCHER.toString()));
        cmd.addAll(args);
        Path out = Files.createTempFile(tmp, "out", ".txt");
        Path err = Files.createTempFile(tmp, "err", ".txt");
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectOutput(out.toFile()).redirectError(err.toFile());
        pb.environment().remove("ARDUSIM_CLASSPATH");
        pb.environment().putAll(env);
        Process p = pb.start();
        try {
            assertThat(p.waitFor(150, TimeUnit.SECONDS)).as("the launcher ended: %s", cmd).isTrue();
            return new Launched(p.exitValue(), Files.readString(out), Files.readString(err));
        } finally {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
        }
    }

    private static JsonObject summaryOf(Launched r) throws IOException {
        List<String> out = r.out().strip().lines().toList();
        assertThat(out).as("standard output is the results folder alone").hasSize(1);
        Path folder = Path.of(out.get(0));
        assertThat(folder).isDirectory();
        return JsonParser.parseString(Files.readString(folder.resolve("summary.json"))).getAsJsonObject();
    }
}
