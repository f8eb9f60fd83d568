package org.ardusim.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import javax.swing.JButton;
import org.ardusim.cli.Main;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * {@code ardusim gui} with the experiment flags, as a user types it: the configuration dialog opens filled in
 * from them, every field can still be changed before Start, and Cancel ends the role with exit 0.
 */
@ExtendWith(RequiresDisplay.class)
class GuiFlagsTest {
    private static final Duration WAIT = Duration.ofSeconds(20);

    @AfterEach
    void close() {
        Edt.disposeAll();
    }

    @Test
    void theFlagsFillTheConfigurationDialogAndTheUserCanStillChangeThem() throws Exception {
        CompletableFuture<Integer> exit = CompletableFuture.supplyAsync(() -> Main.execute("gui", "--missions",
                "missions/ten", "--uavs", "10", "--speedup", "5", "--protocol", "mbcap", "--set",
                "radio.model=FIXED_RANGE", "--set", "uavs.basePort=34000"));
        ConfigDialog d = Edt.awaitWindow("the configuration dialog", WAIT, ConfigDialog.class);
        assertThat(Edt.call(() -> d.fieldText("missions.path"))).isEqualTo("missions/ten");
        assertThat(Edt.call(() -> d.fieldText("uavs.count"))).isEqualTo("10");
        assertThat(Edt.call(() -> d.fieldText("simulation.speedup"))).isEqualTo("5");
        assertThat(Edt.call(() -> d.fieldText("protocol.name"))).isEqualTo("mbcap");
        assertThat(Edt.call(() -> d.fieldText("radio.model"))).isEqualTo("FIXED_RANGE");
        assertThat(Edt.call(() -> d.fieldText("uavs.basePort"))).isEqualTo("34000");
        Edt.await("the missions previewed", WAIT, () -> d.previewMap().snapshot().planned().size() == 10);
        assertThat(Edt.call(d::startEnabled)).isTrue();

        Edt.run(() -> d.setFieldText("uavs.count", "4"));
        assertThat(Edt.call(() -> d.currentConfig().uavs().count())).isEqualTo(4);
        assertThat(Edt.call(() -> d.currentConfig().simulation().speedup())).isEqualTo(5);
        Edt.run(() -> ((JButton) ConfigDialogTest.find(d, "cancel")).doClick());
        assertThat(exit.get(20, TimeUnit.SECONDS)).isZero();
    }
}
