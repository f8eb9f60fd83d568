package org.ardusim.sitl;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;

/** Fake arducopter executables (python3 scripts) for process-handling tests, and free port plans. */
final class FakeSitl {
    private static final String SCRIPT = """
            #!/usr/bin/env python3
            # A stand-in for arducopter SITL: listens on SITL's port for instance -I, prints like SITL.
            # Ports as SITL_cmdline.cpp sets them: -I adds 10*I to the base port only while it is the default
            # 5760; --base-port sets it exactly.
            import os, socket, sys
            args = sys.argv[1:]
            port = 5760
            for k, a in enumerate(args):
                if a == '-I' and port == 5760:
                    port += 10 * int(args[k + 1])
                elif a == '--base-port':
                    port = int(args[k + 1])
            mode = os.path.basename(sys.argv[0])
            print('fake arducopter ' + ' '.join(args), flush=True)
            if 'crash' in mode:
                print('Segmentation fault (fake)', flush=True)
                sys.exit(3)
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            try:
                s.bind(('127.0.0.1', port))
            except OSError:
                print('bind failed on port %d' % port, flush=True)
                sys.exit(1)
            s.listen(4)
            print('bind port %d for SERIAL0' % port, flush=True)
            if 'silent' not in mode:
                print('SERIAL0 on TCP port %d' % port, flush=True)
                print('Waiting for connection ....', flush=True)
            while True:
                c, _ = s.accept()
                c.close()
            """;

    private FakeSitl() {
    }

    /** Writes an executable fake named {@code name} ("fake-ok", "fake-crash", "fake-silent") into dir. */
    static Path write(Path dir, String name) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, SCRIPT.stripIndent());
        Files.setPosixFilePermissions(p, PosixFilePermissions.fromString("rwxr-xr-x"));
        return p;
    }

    /** A base port in the runner's test range (33000–35999) whose SITL ports for {@code count} instances are free. */
    static int freeBase(int count) {
        return org.ardusim.testing.Sitl.freeBasePort(count);
    }
}
