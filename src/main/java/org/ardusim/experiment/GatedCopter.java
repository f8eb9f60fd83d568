package org.ardusim.experiment;

import java.lang.reflect.InvocationHandler;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Proxy;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.function.Supplier;
import org.ardusim.copter.CommandResult;
import org.ardusim.copter.Copter;

/**
 * The {@link Copter} a real UAV's protocol is given: the Controller itself until an emergency closes the gate,
 * then every flight command is refused at once (DENIED, naming the emergency) while telemetry, parameter reads,
 * mission reads and waits still work. So a protocol thread that ignores its interrupt cannot take the
 * multicopter back from the companion's LAND, RTL or the pilot.
 *
 * <p>A {@link Proxy} rather than a hand-written delegate: every method of the interface, present and future, is
 * gated by one rule. Default methods (the blocking forms) run on the proxy, so they go through the gate too; only
 * {@link Copter#waitFor}, how they wait, is the delegate's (through its experiment clock).
 */
final class GatedCopter {
    /** Methods that only read or wait: never refused. */
    private static final Set<String> READS = Set.of("readyAsync", "linkUpAsync", "getParamAsync", "getMissionAsync",
            "waitUntilAsync", "readyToArmAsync", "runPreArmChecksAsync");

    private GatedCopter() {
    }

    /**
     * A copter that forwards to {@code delegate} while {@code closedBecause} returns null, and refuses flight
     * commands with its text once it does not.
     */
    static Copter of(Copter delegate, Supplier<String> closedBecause) {
        InvocationHandler h = (proxy, method, args) -> {
            if (method.isDefault() && !method.getName().equals("waitFor")) {
                return InvocationHandler.invokeDefault(proxy, method, args);   // waitFor: the Controller's clock
            }
            if (method.getDeclaringClass() == Object.class) {
                return objectMethod(proxy, delegate, method, args);
            }
            String why = closedBecause.get();
            if (why != null && method.getReturnType() == CompletableFuture.class && !READS.contains(method.getName())) {
                return CompletableFuture.completedFuture(CommandResult.of(CommandResult.Status.DENIED,
                        "refused: " + why));
            }
            try {
                return method.invoke(delegate, args);
            } catch (InvocationTargetException e) {
                throw e.getCause();
            }
        };
        return (Copter) Proxy.newProxyInstance(Copter.class.getClassLoader(), new Class<?>[] {Copter.class}, h);
    }

    private static Object objectMethod(Object proxy, Copter delegate, Method m, Object[] args) {
        return switch (m.getName()) {
            case "equals" -> proxy == args[0];
            case "hashCode" -> System.identityHashCode(proxy);
            default -> "gated " + delegate;
        };
    }
}
