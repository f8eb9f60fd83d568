package org.ardusim.protocol.formation;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.ardusim.protocol.formation.SafeTakeOff.Point;
import org.junit.jupiter.api.Test;

class SafeTakeOffTest {

    @Test
    void assignsEachUavToTheNearestFreeSlotWithoutCrossings() {
        // ground: a line eastward; slots: the same line reversed, 1 m north: the optimum is straight up
        List<Point> ground = new ArrayList<>();
        List<Point> slots = new ArrayList<>();
        for (int i = 0; i < 6; i++) {
            ground.add(new Point(i * 10, 0));
            slots.add(new Point((5 - i) * 10, 1));
        }
        SafeTakeOff.Plan p = SafeTakeOff.plan(ground, slots, 5);
        int[] t = p.targetOfUav();
        for (int i = 0; i < 6; i++) {
            assertThat(slots.get(t[i]).eastM()).isEqualTo(ground.get(i).eastM());
        }
        assertThat(p.waves()).hasSize(1);   // short parallel hops 10 m apart: all at once
    }

    @Test
    void pathsCloserThanTheSeparationGoInDifferentWavesAndNoOptimalPathsCross() {
        List<Point> ground = new ArrayList<>();
        for (int i = 0; i < 20; i++) {
            ground.add(new Point(i * 3, 0));   // 3 m apart on the ground
        }
        List<Slot> f = Formation.MATRIX.slots(20, 10, 0);
        List<Point> slots = f.stream().map(s -> new Point(30 + s.east(0), 60 + s.north(0))).toList();
        SafeTakeOff.Plan p = SafeTakeOff.plan(ground, slots, 5);
        int[] t = p.targetOfUav();
        int[] wave = p.waveOfUav();
        assertThat(p.waves().stream().mapToInt(List::size).sum()).isEqualTo(20);
        for (int i = 0; i < 20; i++) {
            for (int j = i + 1; j < 20; j++) {
                double d = SafeTakeOff.segmentDistanceM(ground.get(i), slots.get(t[i]), ground.get(j), slots.get(t[j]));
                assertThat(d).as("paths of %d and %d", i, j).isGreaterThan(0);
                if (wave[i] == wave[j]) {
                    assertThat(d).as("same wave %d and %d", i, j).isGreaterThanOrEqualTo(5);
                }
            }
        }
        assertThat(p.waves().size()).isGreaterThan(1);
    }

    @Test
    void segmentDistance() {
        assertThat(SafeTakeOff.segmentDistanceM(new Point(0, 0), new Point(10, 0), new Point(5, -5), new Point(5, 5)))
                .isZero();
        assertThat(SafeTakeOff.segmentDistanceM(new Point(0, 0), new Point(10, 0), new Point(0, 3), new Point(10, 3)))
                .isEqualTo(3);
    }

    @Test
    void aPinnedUavKeepsItsSlotEvenWhenAnotherIsNearer() {
        List<Point> ground = List.of(new Point(0, 0), new Point(50, 0));
        List<Point> slots = List.of(new Point(50, 1), new Point(0, 1));
        assertThat(SafeTakeOff.plan(ground, slots, 5, new int[] {0, -1}).targetOfUav()).containsExactly(0, 1);
        assertThat(SafeTakeOff.plan(ground, slots, 5).targetOfUav()).containsExactly(1, 0);
    }
}
