package org.ardusim.gui.map;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

class LiveMapModelTest {

    private static UavSnapshot at(int id, double e, double n, double alt) {
        return new UavSnapshot(id, 39.48, -0.34, e, n, alt, 5, 0, "AUTO", 90, "", false);
    }

    @Test
    void updatesBecomeOneSnapshotPerPublicationWithPathsOfAirborneUavs() {
        LiveMapModel model = new LiveMapModel(TestScenes.HOME, List.of(), MapSnapshot.Wind.CALM, 2.5);
        assertThat(model.latest().version()).isZero();
        model.update(at(1, 0, 0, 0));
        model.update(at(0, 0, 0, 10));
        MapSnapshot first = model.publish();
        model.update(at(0, 5, 0, 10));
        model.update(at(1, 0, 0, 0.1));
        MapSnapshot second = model.publish();

        assertThat(model.latest()).isSameAs(second);
        assertThat(second.version()).isGreaterThan(first.version());
        assertThat(second.uavs()).extracting(UavSnapshot::id).containsExactly(0, 1);
        assertThat(second.flown()).containsOnlyKeys(0);
        assertThat(second.flown().get(0).size()).isEqualTo(2);
        assertThat(first.flown().get(0).size()).as("an earlier snapshot does not change").isEqualTo(1);
        assertThat(second.collisionRadiusM()).isEqualTo(2.5);
    }
}
