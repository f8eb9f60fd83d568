package org.ardusim.copter;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.HashMap;
import java.util.Map;
import org.ardusim.mavlink.MavCmd;

/** Names of MAV_CMD numbers for messages: {@code NAV_TAKEOFF}, or {@code MAV_CMD 4242} when unknown. */
final class CommandNames {
    private static final Map<Integer, String> NAMES = names();

    private CommandNames() {
    }

    static String of(int command) {
        String n = NAMES.get(command);
        return n != null ? n : "MAV_CMD " + command;
    }

    private static Map<Integer, String> names() {
        Map<Integer, String> m = new HashMap<>();
        for (Field f : MavCmd.class.getFields()) {
            if (Modifier.isStatic(f.getModifiers()) && f.getType() == int.class) {
                try {
                    m.put(f.getInt(null), f.getName());
                } catch (IllegalAccessException e) {
                    throw new IllegalStateException(e);
                }
            }
        }
        return Map.copyOf(m);
    }
}
