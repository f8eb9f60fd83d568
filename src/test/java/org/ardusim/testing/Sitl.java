package org.ardusim.testing;

import java.nio.file.Path;
import java.util.Optional;
import org.ardusim.experiment.config.Backend;
import org.ardusim.sitl.SitlBinary;
import org.ardusim.sitl.SitlException;
import org.junit.jupiter.api.Assumptions;

/**
 * The ArduCopter SITL binary for tests, found as the product finds it ({@link SitlBinary#locate}): the
 * {@code ARDUSIM_SITL} environment variable, else {@code sitl/arducopter} in the project (git-ignored). Tests that
 * need it skip, saying why, when there is none (CI has none): {@link RequiresSitl} on a class or method, or
 * {@link #assumeAvailable(Backend)} in a case parameterized over the backend.
 */
public final class Sitl {
    /** Why a SITL test did not run. */
    public static final String SKIP_REASON = "no ArduCopter SITL binary: set " + SitlBinary.ENV
            + "=/path/to/arducopter or put it at sitl/arducopter to run the SITL cases";

    private Sitl() {
    }

    /** The binary, when there is one. */
    public static Optional<Path> binary() {
        try {
            return Optional.of(SitlBinary.locate(null, null, System.getenv(), Path.of("")));
        } catch (SitlException e) {
            return Optional.empty();
        }
    }

    /** The binary's absolute path as a string; call only where {@link #binary()} is present. */
    public static String path() {
        return binary().orElseThrow(() -> new IllegalStateException(SKIP_REASON)).toString();
    }

    /**
     * A base port whose SITL ports for {@code count} instances are free now, inside the runner's test range
     * (33000–35999), from a random start so that parallel test runs seldom race for the same range.
     */
    public static int freeBasePort(int count) {
        int start = 33000 + 10 * java.util.concurrent.ThreadLocalRandom.current().nextInt(250 - Math.min(count, 200));
        try {
            int base = org.ardusim.sitl.SitlLauncher.freeBasePort(count, start);
            if (base + 10 * count > 36000) {
                base = org.ardusim.sitl.SitlLauncher.freeBasePort(count, 33000);
            }
            return base;
        } catch (SitlException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }

    /** Skips the calling test (an assumption, reported as skipped with the reason) on SITL without a binary. */
    public static void assumeAvailable(Backend backend) {
        if (backend == Backend.SITL) {
            Assumptions.assumeTrue(binary().isPresent(), SKIP_REASON);
        }
    }
}
