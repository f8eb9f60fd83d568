package org.ardusim.protocol.formation;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.util.List;
import org.junit.jupiter.api.Test;

class FormationTest {

    private static double minPairM(List<Slot> s) {
        double min = Double.POSITIVE_INFINITY;
        for (int i = 0; i < s.size(); i++) {
            for (int j = i + 1; j < s.size(); j++) {
                min = Math.min(min, s.get(i).distanceM(s.get(j)));
            }
        }
        return min;
    }

    @Test
    void everyShapeHasTheMasterAtSlotZeroAndKeepsTheSpacing() {
        for (Formation f : Formation.values()) {
            for (int n : new int[] {1, 2, 3, 7, 10, 25, 50}) {
                List<Slot> s = f.slots(n, 8, 42);
                assertThat(s).as("%s %d", f, n).hasSize(n);
                assertThat(s.get(0)).isEqualTo(new Slot(0, 0));
                if (n > 1) {
                    assertThat(minPairM(s)).as("%s %d", f, n).isGreaterThanOrEqualTo(8 - 1e-9);
                }
            }
        }
    }

    @Test
    void lineAlternatesRightAndLeftAbreast() {
        assertThat(Formation.LINE.slots(5, 10, 0)).containsExactly(new Slot(0, 0), new Slot(10, 0),
                new Slot(-10, 0), new Slot(20, 0), new Slot(-20, 0));
    }

    @Test
    void matrixIsAGridAndCircleIsARing() {
        List<Slot> m = Formation.MATRIX.slots(9, 5, 0);
        assertThat(m).contains(new Slot(-5, 5), new Slot(5, -5), new Slot(0, 5));
        List<Slot> c = Formation.CIRCLE.slots(7, 5, 0);
        for (int i = 1; i < 7; i++) {
            assertThat(c.get(i).rangeM()).isCloseTo(c.get(1).rangeM(), offset(1e-9));
        }
        assertThat(c.get(1).rangeM()).isGreaterThanOrEqualTo(5);
    }

    @Test
    void randomIsReproducibleFromItsSeed() {
        assertThat(Formation.RANDOM.slots(20, 5, 3)).isEqualTo(Formation.RANDOM.slots(20, 5, 3))
                .isNotEqualTo(Formation.RANDOM.slots(20, 5, 4));
    }

    @Test
    void slotsTurnWithTheMastersHeading() {
        Slot right = new Slot(10, 0);
        assertThat(right.east(0)).isCloseTo(10, offset(1e-9));
        assertThat(right.north(0)).isCloseTo(0, offset(1e-9));
        assertThat(right.east(90)).isCloseTo(0, offset(1e-9));   // heading east: its right is south
        assertThat(right.north(90)).isCloseTo(-10, offset(1e-9));
        Slot ahead = new Slot(0, 10);
        assertThat(ahead.east(90)).isCloseTo(10, offset(1e-9));
    }

    @Test
    void badInputIsRefusedWithTheReason() {
        assertThatThrownBy(() -> Formation.parse("blob")).hasMessageContaining("line, matrix, circle, random");
        assertThat(Formation.parse(" Circle ")).isEqualTo(Formation.CIRCLE);
        assertThatThrownBy(() -> Formation.LINE.slots(0, 5, 0)).hasMessageContaining("count");
        assertThatThrownBy(() -> Formation.LINE.slots(3, -1, 0)).hasMessageContaining("spacingM");
    }
}
