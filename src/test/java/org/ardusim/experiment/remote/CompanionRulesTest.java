package org.ardusim.experiment.remote;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetAddress;
import java.time.Duration;
import java.util.List;
import java.util.Map;
import java.util.OptionalInt;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The companion's state rule and texts, on made-up statuses and tickets at a fixed time. */
class CompanionRulesTest {
    private static final long NOW = 1_000_000_000_000L;

    private static HeardUav heard(int id, String state, double secondsAgo) {
        UavStatus s = new UavStatus(id, state, 39.5, -0.35, 0, 0, 0, "GUIDED", false, 90, 12.5, "none", "", 0, 0, "");
        return new HeardUav(s, NOW - (long) (secondsAgo * 1e9), InetAddress.getLoopbackAddress());
    }

    private record Ticket(ControlCommand command, Set<Integer> targets, Map<Integer, String> acknowledged)
            implements CommandTicket {
        @Override
        public long seq() {
            return 1;
        }

        @Override
        public boolean complete() {
            return acknowledged.keySet().containsAll(targets);
        }

        @Override
        public boolean awaitComplete(Duration timeout) {
            return complete();
        }
    }

    @Test
    void setupNeedsEveryRecentlyHeardUavWaitingForItAndIgnoresSilentOnes() {
        assertThat(CompanionRules.setupAllowed(List.of(), NOW)).isFalse();
        assertThat(CompanionRules.setupAllowed(List.of(heard(3, "WAITING_SETUP", 0.4),
                heard(7, "WAITING_SETUP", 1)), NOW)).isTrue();
        assertThat(CompanionRules.setupAllowed(List.of(heard(3, "WAITING_SETUP", 0.4),
                heard(7, "CONNECTING", 1)), NOW)).isFalse();
        assertThat(CompanionRules.setupAllowed(List.of(heard(3, "WAITING_SETUP", 0.4),
                heard(7, "CONNECTING", 9)), NOW)).as("UAV 7 silent").isTrue();
        assertThat(CompanionRules.setupAllowed(List.of(heard(7, "WAITING_SETUP", 9)), NOW)).as("only silent")
                .isFalse();
        assertThat(CompanionRules.whyNot(ControlCommand.SETUP, List.of(heard(3, "WAITING_SETUP", 0),
                heard(7, "CONNECTING", 0)), NOW)).isEqualTo("not every UAV is WAITING_SETUP: UAV 7 is CONNECTING");
    }

    @Test
    void startNeedsEveryRecentlyHeardUavReadyToStart() {
        assertThat(CompanionRules.startAllowed(List.of(heard(3, "READY_TO_START", 0),
                heard(7, "READY_TO_START", 2)), NOW)).isTrue();
        assertThat(CompanionRules.startAllowed(List.of(heard(3, "READY_TO_START", 0),
                heard(7, "SETUP", 2)), NOW)).isFalse();
    }

    @Test
    void acknowledgementsNameWhoDidNotAnswerAndWhoRefused() {
        assertThat(CompanionRules.acknowledgements(new Ticket(ControlCommand.START, Set.of(3, 7, 12),
                Map.of(3, "started", 7, "started", 12, "started")))).isEqualTo("START: acknowledged by 3 of 3");
        assertThat(CompanionRules.acknowledgements(new Ticket(ControlCommand.LAND, Set.of(7, 12),
                Map.of(7, "LAND sent")))).isEqualTo("LAND: acknowledged by 1 of 2; no answer from UAV 12");
        assertThat(CompanionRules.acknowledgements(new Ticket(ControlCommand.START, Set.of(3, 4),
                Map.of(3, "started", 4, "refused: no setup yet"))))
                .isEqualTo("START: acknowledged by 2 of 2; UAV 4 refused: no setup yet");
    }

    @Test
    void confirmationsNameWhatAndWhom() {
        assertThat(CompanionRules.question(ControlCommand.LAND, OptionalInt.of(7), 3))
                .isEqualTo("Land UAV 7? [yes/N]");
        assertThat(CompanionRules.confirmMessage(ControlCommand.LAND, OptionalInt.of(7), 3))
                .isEqualTo("Land UAV 7 now? Its protocol is stopped and it lands where it is.");
        assertThat(CompanionRules.confirmMessage(ControlCommand.RECOVER_CONTROL, OptionalInt.empty(), 3))
                .isEqualTo("Recover control of all 3 UAVs now? Their protocols are stopped and their RC overrides "
                        + "are released: the pilot's transmitter flies them.");
    }
}
