package org.ardusim.copter;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.ardusim.copter.CommandResult.Status;
import org.ardusim.link.NioLoop;
import org.ardusim.link.TcpClientLink;
import org.ardusim.mavlink.CopterMode;
import org.ardusim.mavlink.MavAutopilot;
import org.ardusim.mavlink.MavModeFlag;
import org.ardusim.mavlink.MavType;
import org.ardusim.mavlink.MavlinkEncoder;
import org.ardusim.mavlink.MavlinkParser;
import org.ardusim.mavlink.messages.CommandLong;
import org.ardusim.mavlink.messages.Heartbeat;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** A hand-made vehicle on a real socket that dies while a command is in flight. */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class ControllerTcpTest {
    @Test
    void vehicleDyingWithACommandInFlightFailsItAtOnceWithLinkLost() throws Exception {
        try (NioLoop loop = new NioLoop("tcp-test-loop");
             ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            Controller c = new Controller(TcpClientLink.localhost(loop, server.getLocalPort()),
                    ControllerConfig.defaults(7)).start();
            CompletableFuture<CommandResult> pending;
            try (Socket s = server.accept()) {
                OutputStream out = s.getOutputStream();
                out.write(MavlinkEncoder.toBytes(new Heartbeat(MavType.QUADROTOR, MavAutopilot.ARDUPILOTMEGA,
                        MavModeFlag.CUSTOM_MODE_ENABLED, CopterMode.GUIDED.number(), 4, 3), 0, 1, 1));
                out.flush();
                assertThat(c.awaitLinkUp(java.time.Duration.ofSeconds(10))).isTrue();
                // the first stream request arrives and is never answered: a command is in flight
                CompletableFuture<CommandLong> seen = new CompletableFuture<>();
                MavlinkParser parser = new MavlinkParser(f -> {
                    if (f.msgId() == CommandLong.ID) {
                        seen.complete(CommandLong.decode(f.reader()));
                    }
                });
                pending = c.setSpeedAsync(3);
                InputStream in = s.getInputStream();
                byte[] buf = new byte[512];
                while (!seen.isDone()) {
                    int n = in.read(buf);
                    if (n < 0) {
                        break;
                    }
                    parser.feed(buf, 0, n);
                }
                assertThat(seen.get()).isNotNull();
                assertThat(c.state()).isEqualTo(ControllerState.COMMAND_WAIT_ACK);
            }
            // socket closed by the "vehicle": everything pending fails now, not after the retries
            CommandResult r = pending.get(5, TimeUnit.SECONDS);
            assertThat(r.status()).isEqualTo(Status.LINK_LOST);
            assertThat(r.message()).contains("UAV 7", "link tcp:127.0.0.1:", "down"); // "closed by peer" or a reset
            c.close();
        }
    }
}
