#!/usr/bin/env python3
"""Record a reference track on real ArduCopter SITL: start one SITL instance, fly one scenario on it, stop it.

Usage: fidelity_record.py SITL_BINARY SCENARIO OUT.csv [--port P] [--defaults A.parm,B.parm] [--keep-log DIR]
         [--scenario-script PATH]

SCENARIO is one of fly_scenario.py's (takeoff_land, guided_goto, auto_square, speed_change, wind_loiter) or one of
fidelity_scenarios.py's (spline_path, loiter_turns, wind_goto); the first kind needs --scenario-script pointing at
fly_scenario.py. SITL runs in a fresh temporary directory (removed afterwards) with
  arducopter -S --model + --speedup 1 --defaults DEFAULTS -I0 --base-port P --home 39.482,-0.346,10,0
so that this process is its parent (SITL exits when its parent does). --keep-log DIR turns DataFlash logging on and
copies the log there (for analysis: PSCN/PSCE hold the position controller's targets). Exit status 0 when the flight
was recorded.
"""
import argparse
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
OWN = ("spline_path", "loiter_turns", "wind_goto")


def wait_port(port, proc, timeout):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if proc.poll() is not None:
            return False
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.5):
                return True
        except OSError:
            time.sleep(0.2)
    return False


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sitl")
    ap.add_argument("scenario")
    ap.add_argument("out")
    ap.add_argument("--port", type=int, default=39500)
    ap.add_argument("--defaults", default="")
    ap.add_argument("--keep-log", default="")
    ap.add_argument("--scenario-script", default="")
    a = ap.parse_args()
    if not os.access(a.sitl, os.X_OK):
        sys.exit("fidelity_record: %s is not an executable SITL binary" % a.sitl)
    if a.scenario in OWN:
        script = os.path.join(HERE, "fidelity_scenarios.py")
    elif a.scenario_script:
        script = a.scenario_script
    else:
        sys.exit("fidelity_record: %s needs --scenario-script (the shared fly_scenario.py)" % a.scenario)
    work = tempfile.mkdtemp(prefix="ardusim-fidelity-sitl-")
    defaults = [os.path.abspath(p) for p in a.defaults.split(",") if p]
    if a.keep_log:
        extra = os.path.join(work, "log.parm")
        with open(extra, "w") as f:
            f.write("LOG_BACKEND_TYPE 1\nLOG_DISARMED 0\n")
        defaults.append(extra)
    cmd = [os.path.abspath(a.sitl), "-S", "--model", "+", "--speedup", "1", "-I0", "--base-port", str(a.port),
           "--home", "39.482,-0.346,10,0"]
    if defaults:
        cmd += ["--defaults", ",".join(defaults)]
    sitl = subprocess.Popen(cmd, cwd=work, stdout=open(os.path.join(work, "sitl.out"), "w"),
                            stderr=subprocess.STDOUT)
    status = 1
    try:
        if not wait_port(a.port, sitl, 60):
            sys.exit("fidelity_record: SITL did not listen on %d (see %s/sitl.out)" % (a.port, work))
        r = subprocess.run([sys.executable, script, "tcp:127.0.0.1:%d" % a.port, a.scenario, a.out])
        status = r.returncode
        if a.keep_log:
            os.makedirs(a.keep_log, exist_ok=True)
            logs = os.path.join(work, "logs")
            if os.path.isdir(logs):
                for n in os.listdir(logs):
                    if n.upper().endswith(".BIN"):
                        shutil.copy(os.path.join(logs, n), os.path.join(a.keep_log, a.scenario + "-" + n))
    finally:
        sitl.terminate()
        try:
            sitl.wait(10)
        except subprocess.TimeoutExpired:
            sitl.kill()
            sitl.wait()
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(status)


if __name__ == "__main__":
    main()
