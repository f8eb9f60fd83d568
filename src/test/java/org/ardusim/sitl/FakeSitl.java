package org.ardusim.sitl;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.concurrent.ThreadLocalRandom;

/** Fake arducopter executables (python3 scripts) for process-handling tests, and free port plans. */
final class FakeSitl {
    private static final String SCRIPT = """
            #!/usr/bin/env python3
            # A stand-in for arducopter SITL: listens on SITL's port for instance -I, prints like SITL.
            import os, socket, sys
            args = sys.argv[1:]
            inst = int(args[args.index('-I') + 1]) if '-I' in args else 0
            base = int(args[args.index('--base-port') + 1]) if '--base-port' in args else 5760
            mode = os.path.basename(sys.argv[0])
            port = base + 10 * inst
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

    /** A base port whose SITL ports for {@code count} instances are all free now. */
    static int freeBase(int count) {
        for (int attempt = 0; attempt < 50; attempt++) {
            int base = 20000 + 10 * ThreadLocalRandom.current().nextInt(3000);
            if (allFree(base, count)) {
                return base;
            }
        }
        throw new IllegalStateException("no free port range");
    }

    private static boolean allFree(int base, int count) {
        for (int i = 0; i < count; i++) {
            for (int d : new int[] {0, 2, 3}) {
                try (ServerSocket s = new ServerSocket(base + 10 * i + d, 1, InetAddress.getLoopbackAddress())) {
                    s.getLocalPort();
                } catch (IOException e) {
                    return false;
                }
            }
        }
        return true;
    }
}
