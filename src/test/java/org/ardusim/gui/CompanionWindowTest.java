package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Component;
import java.awt.Container;
import java.awt.Window;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.swing.AbstractButton;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import org.ardusim.experiment.Emergency;
import org.ardusim.experiment.Swarm;
import org.ardusim.experiment.remote.CompanionStation;
import org.ardusim.experiment.remote.ControlConfig;
import org.ardusim.gui.map.TileSource;
import org.ardusim.gui.map.UavSnapshot;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * The companion window against a real station and real UAV control endpoints on the loopback broadcast
 * address: the table and the map show what is heard, Setup all follows the state rule and names the swarm,
 * an emergency on the selected UAV asks first and reaches that UAV only.
 */
@ExtendWith(RequiresDisplay.class)
class CompanionWindowTest {
    private static final Duration WAIT = Duration.ofSeconds(20);
    private final List<LoopbackUav> uavs = new ArrayList<>();
    private final CountDownLatch closed = new CountDownLatch(1);
    private ControlConfig config;
    private CompanionStation station;
    private CompanionWindow window;

    @BeforeEach
    void openStation() {
        config = LoopbackUav.loopbackConfig();
        station = new CompanionStation(config);
    }

    @AfterEach
    void closeEverything() throws InterruptedException {
        Edt.disposeAll();
        station.close();
        for (LoopbackUav u : uavs) {
            u.close();
        }
    }

    private void addUavs(String state, int... ids) {
        for (int id : ids) {
            uavs.add(new LoopbackUav(id, config, 39.4826 + id * 1e-4, -0.3462 + id * 1.5e-4, state));
        }
    }

    private LoopbackUav uav(int id) {
        return uavs.stream().filter(u -> u.id() == id).findFirst().orElseThrow();
    }

    private CompanionWindow open() {
        window = Edt.call(() -> {
            CompanionWindow w = new CompanionWindow(station, "127.255.255.255:" + config.port(),
                    TileSource.disabled(), closed::countDown);
            w.setVisible(true);
            return w;
        });
        return window;
    }

    private JButton button(String name) {
        return (JButton) ConfigDialogTest.find(window.getContentPane(), name);
    }

    private void awaitRows(int n) {
        Edt.await(n + " UAVs in the table", WAIT, () -> window.model().getRowCount() == n);
    }

    @Test
    @Timeout(60)
    void theHeardUavsAreInTheTableAndOnTheSameMapAsTheSimulators() {
        addUavs("WAITING_SETUP", 3, 7, 12);
        open();
        assertThat(Edt.call(window::getTitle)).isEqualTo("ArduSim companion — 127.255.255.255:" + config.port());
        awaitRows(3);
        Edt.await("the three UAVs on the map", WAIT, () -> window.map().snapshot().uavs().size() == 3);
        assertThat(Edt.call(() -> window.map().snapshot().uavs())).extracting(UavSnapshot::id)
                .containsExactly(3, 7, 12);
        UavSnapshot seven = Edt.call(() -> window.map().snapshot().uavs().get(1));
        assertThat(seven.latDeg()).isEqualTo(39.4826 + 7 * 1e-4);
        assertThat(seven.eastM()).isPositive();
        assertThat(Edt.call(() -> window.map().snapshot().origin().latDeg())).isEqualTo(39.4826 + 3 * 1e-4);
        assertThat(Edt.call(() -> window.model().getValueAt(1, 1))).isEqualTo("WAITING_SETUP");
        assertThat(Edt.call(() -> window.model().getValueAt(1, 0))).isEqualTo(7);
        assertThat(Edt.call(() -> window.model().silent(1))).isFalse();
    }

    @Test
    @Timeout(60)
    void setupAllIsEnabledOnlyWhenAllWaitForSetupAndNamesTheSwarm() throws Exception {
        addUavs("WAITING_SETUP", 3, 12);
        addUavs("CONNECTING", 7);
        open();
        awaitRows(3);
        Edt.await("UAV 7 CONNECTING in the table", WAIT, () -> "CONNECTING".equals(window.model().getValueAt(1, 1)));
        assertThat(Edt.call(() -> button("setupAll").isEnabled())).isFalse();
        assertThat(Edt.call(() -> button("startAll").isEnabled())).isFalse();
        uav(7).setState("WAITING_SETUP");
        Edt.await("Setup all enabled", WAIT, () -> button("setupAll").isEnabled());
        assertThat(Edt.call(() -> button("startAll").isEnabled())).isFalse();
        Edt.run(() -> button("setupAll").doClick());
        for (LoopbackUav u : uavs) {
            Swarm s = u.swarm().get(WAIT.toSeconds(), TimeUnit.SECONDS);
            assertThat(s.members()).extracting(Swarm.Member::id).containsExactly(3, 7, 12);
        }
        Edt.await("the acknowledgements in the status line", WAIT,
                () -> window.statusText().equals("SETUP: acknowledged by 3 of 3"));
        Edt.await("Start all enabled once all are READY_TO_START", WAIT, () -> button("startAll").isEnabled());
        assertThat(Edt.call(() -> button("setupAll").isEnabled())).isFalse();
        Edt.run(() -> button("startAll").doClick());
        for (LoopbackUav u : uavs) {
            u.started().get(WAIT.toSeconds(), TimeUnit.SECONDS);
        }
        Edt.await("START acknowledged", WAIT, () -> window.statusText().equals("START: acknowledged by 3 of 3"));
    }

    @Test
    @Timeout(60)
    void landOnTheSelectedUavAsksAndConfirmingReachesOnlyThatUav() {
        addUavs("TEST_IN_PROGRESS", 3, 7, 12);
        open();
        awaitRows(3);
        assertThat(Edt.call(() -> button("land").isEnabled())).as("nothing selected").isFalse();
        Edt.run(() -> window.selectUav(7));
        Edt.await("Land enabled", WAIT, () -> button("land").isEnabled());
        SwingUtilities.invokeLater(() -> button("land").doClick());
        Edt.await("the confirmation", WAIT, () -> confirmation().isPresent());
        assertThat(Edt.call(() -> String.valueOf(confirmation().orElseThrow().getMessage())))
                .isEqualTo("Land UAV 7 now? Its protocol is stopped and it lands where it is.");
        Edt.run(() -> press(confirmation().orElseThrow(), "Land"));
        LoopbackUav.await("UAV 7 told to land", WAIT, () -> uav(7).emergencies().equals(List.of(Emergency.LAND)));
        Edt.await("LAND acknowledged", WAIT, () -> window.statusText().equals("LAND: acknowledged by 1 of 1"));
        assertThat(uav(3).emergencies()).isEmpty();
        assertThat(uav(12).emergencies()).isEmpty();
    }

    @Test
    @Timeout(60)
    void cancellingTheConfirmationSendsNothing() {
        addUavs("TEST_IN_PROGRESS", 3, 7);
        open();
        awaitRows(2);
        Edt.run(() -> window.selectUav(7));
        SwingUtilities.invokeLater(() -> button("land").doClick());
        Edt.await("the confirmation", WAIT, () -> confirmation().isPresent());
        Edt.run(() -> press(confirmation().orElseThrow(), "Cancel"));
        Edt.await("the status line saying so", WAIT, () -> window.statusText().equals("LAND: not sent (cancelled)"));
        assertThat(uav(3).emergencies()).isEmpty();
        assertThat(uav(7).emergencies()).isEmpty();
    }

    @Test
    @Timeout(60)
    void rtlOnAllUavsNamesThemAllAndReachesEveryOne() {
        addUavs("TEST_IN_PROGRESS", 3, 7);
        open();
        awaitRows(2);
        Edt.run(() -> ((AbstractButton) ConfigDialogTest.find(window.getContentPane(), "targetAll")).doClick());
        Edt.await("RTL enabled for all", WAIT, () -> button("rtl").isEnabled());
        SwingUtilities.invokeLater(() -> button("rtl").doClick());
        Edt.await("the confirmation", WAIT, () -> confirmation().isPresent());
        assertThat(Edt.call(() -> String.valueOf(confirmation().orElseThrow().getMessage())))
                .startsWith("Send all 2 UAVs home (RTL) now?");
        Edt.run(() -> press(confirmation().orElseThrow(), "RTL"));
        LoopbackUav.await("both told to return", WAIT, () -> uavs.stream()
                .allMatch(u -> u.emergencies().equals(List.of(Emergency.RTL))));
        Edt.await("RTL acknowledged", WAIT, () -> window.statusText().equals("RTL: acknowledged by 2 of 2"));
    }

    @Test
    @Timeout(60)
    void closingTheWindowClosesTheStation() throws Exception {
        addUavs("WAITING_SETUP", 3);
        open();
        awaitRows(1);
        Edt.run(window::dispose);
        assertThat(closed.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(Edt.call(window::closed)).isTrue();
    }

    @Test
    @Timeout(60)
    void aCommandTheStationCannotSendShowsItsReasonInAnErrorDialog() {
        addUavs("TEST_IN_PROGRESS", 3);
        open();
        awaitRows(1);
        station.close();
        Edt.run(() -> window.selectUav(3));
        SwingUtilities.invokeLater(() -> button("land").doClick());
        Edt.await("the confirmation", WAIT, () -> confirmation().isPresent());
        Edt.run(() -> press(confirmation().orElseThrow(), "Land"));
        Edt.await("the error dialog", WAIT, () -> errorMessage().isPresent());
        assertThat(Edt.call(() -> errorMessage().orElseThrow())).contains("closed");
        assertThat(Edt.call(window::statusText)).startsWith("LAND: not sent: ");
        assertThat(uav(3).emergencies()).isEmpty();
    }

    private static Optional<String> errorMessage() {
        for (Window w : Window.getWindows()) {
            if (w instanceof JDialog d && d.isShowing()) {
                JOptionPane p = find(d, JOptionPane.class);
                if (p != null && p.getMessageType() == JOptionPane.ERROR_MESSAGE) {
                    return Optional.of(String.valueOf(p.getMessage()));
                }
            }
        }
        return Optional.empty();
    }

    /** The emergency confirmation showing now (a JOptionPane with a warning). */
    static Optional<JOptionPane> confirmation() {
        for (Window w : Window.getWindows()) {
            if (w instanceof JDialog d && d.isShowing()) {
                JOptionPane p = find(d, JOptionPane.class);
                if (p != null && p.getMessageType() == JOptionPane.WARNING_MESSAGE) {
                    return Optional.of(p);
                }
            }
        }
        return Optional.empty();
    }

    /** Clicks the dialog button labelled {@code text}. */
    static void press(JOptionPane pane, String text) {
        List<JButton> buttons = new ArrayList<>();
        collect(pane, JButton.class, buttons);
        buttons.stream().filter(b -> text.equals(b.getText())).findFirst()
                .orElseThrow(() -> new AssertionError("no button '" + text + "' in the dialog")).doClick();
    }

    private static <T> T find(Container c, Class<T> type) {
        List<T> all = new ArrayList<>();
        collect(c, type, all);
        return all.isEmpty() ? null : all.get(0);
    }

    private static <T> void collect(Container c, Class<T> type, List<T> into) {
        for (Component k : c.getComponents()) {
            if (type.isInstance(k)) {
                into.add(type.cast(k));
            }
            if (k instanceof Container kc) {
                collect(kc, type, into);
            }
        }
    }
}
