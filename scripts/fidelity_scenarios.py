#!/usr/bin/env python3
"""Fly one of ArduSim's own fidelity scenarios on any MAVLink copter and log its track at 10 Hz.

Usage: fidelity_scenarios.py URL SCENARIO OUT.csv
Scenarios:
  spline_path   GUIDED take-off to 12 m, then AUTO: four SPLINE_WAYPOINTs (one at 15 m), a WAYPOINT home, RTL
  loiter_turns  GUIDED take-off to 12 m, then AUTO: a WAYPOINT 20 m north, LOITER_TURNS 2 turns of radius 20 m
                clockwise round a point 60 m north, a WAYPOINT home, RTL
  wind_goto     SIM_WIND_SPD 5 m/s from 90 deg, GUIDED take-off to 10 m, SET_POSITION_TARGET 150 m north, 40 s, LAND

The copter is flown the same way whatever it is (ArduCopter SITL or ArduSim's embedded vehicle), so the tracks
compare like with like. Track columns (as the shared reference tracks): t (s of vehicle boot time from the first
sample after the scenario starts), lat, lon, alt_rel (m), n, e (m from the start point), vn, ve, vd (m/s), mode,
armed, seq. Exit status 0 when the scenario was flown to its end; 1 with one line saying what failed.
"""
import csv
import math
import sys
import time

from pymavlink import mavutil

SCENARIOS = ("spline_path", "loiter_turns", "wind_goto")
M_PER_DEG = 111320.0


class Flight:
    def __init__(self, url):
        self.m = mavutil.mavlink_connection(url, source_system=255, source_component=190)
        if self.m.wait_heartbeat(timeout=30) is None:
            raise RuntimeError("no heartbeat from " + url)
        self.sys, self.comp = self.m.target_system, self.m.target_component
        self.modes = self.m.mode_mapping()
        self.mode = None
        self.armed = False
        self.seq = -1
        self.pos = None
        self.origin = None
        self.recording = False
        self.boot0 = None
        self.rows = []
        self.cmd(mavutil.mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, 33, 100000)
        self.m.mav.request_data_stream_send(self.sys, self.comp, mavutil.mavlink.MAV_DATA_STREAM_ALL, 10, 1)

    def pump(self, timeout=0.5):
        r = self.m.recv_match(blocking=True, timeout=timeout)
        if r is None:
            return None
        t = r.get_type()
        if t == "HEARTBEAT" and r.get_srcSystem() == self.sys:
            self.mode = r.custom_mode
            self.armed = bool(r.base_mode & mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        elif t == "GLOBAL_POSITION_INT":
            self.pos = r
            if self.recording:
                if self.boot0 is None:
                    self.boot0 = r.time_boot_ms
                o = self.origin
                n = (r.lat / 1e7 - o[0]) * M_PER_DEG
                e = (r.lon / 1e7 - o[1]) * M_PER_DEG * math.cos(math.radians(o[0]))
                self.rows.append([round((r.time_boot_ms - self.boot0) / 1000.0, 3), r.lat / 1e7, r.lon / 1e7,
                                  r.relative_alt / 1000.0, round(n, 3), round(e, 3), r.vx / 100.0, r.vy / 100.0,
                                  r.vz / 100.0, self.mode, int(self.armed), self.seq])
        elif t == "MISSION_CURRENT":
            self.seq = r.seq
        return r

    def wait(self, pred, timeout):
        t0 = time.time()
        while time.time() - t0 < timeout:
            self.pump()
            if pred():
                return True
        return False

    def cmd(self, c, *p):
        p = list(p) + [0] * (7 - len(p))
        self.m.mav.command_long_send(self.sys, self.comp, c, 0, *p)

    def set_mode(self, name):
        self.cmd(mavutil.mavlink.MAV_CMD_DO_SET_MODE, 1, self.modes[name])
        return self.wait(lambda: self.mode == self.modes[name], 10)

    def param(self, name, value):
        self.m.mav.param_set_send(self.sys, self.comp, name.encode(), value, mavutil.mavlink.MAV_PARAM_TYPE_REAL32)
        self.wait(lambda: False, 0.5)

    def offset(self, dn, de):
        o = self.origin
        return o[0] + dn / M_PER_DEG, o[1] + de / (M_PER_DEG * math.cos(math.radians(o[0])))

    def alt(self):
        return self.pos.relative_alt / 1000.0 if self.pos else 0.0

    def arm_and_take_off(self, alt):
        if not self.set_mode("GUIDED"):
            raise RuntimeError("GUIDED refused")
        t0 = time.time()
        while time.time() - t0 < 120 and not self.armed:
            self.cmd(mavutil.mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1)
            self.wait(lambda: self.armed, 3)
        if not self.armed:
            raise RuntimeError("could not arm within 120 s")
        self.cmd(mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt)
        if not self.wait(lambda: self.alt() >= alt * 0.97, 60):
            raise RuntimeError("take-off altitude %.1f m not reached" % alt)

    def upload(self, items):
        """items: (command, lat, lon, alt, frame, p1, p2, p3); item 0 is home."""
        self.m.mav.mission_count_send(self.sys, self.comp, len(items), 0)
        t0 = time.time()
        while time.time() - t0 < 30:
            r = self.m.recv_match(type=["MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"], blocking=True,
                                  timeout=5)
            if r is None:
                break
            if r.get_type() == "MISSION_ACK":
                return r.type == 0
            c, la, lo, al, fr, p1, p2, p3 = items[r.seq]
            self.m.mav.mission_item_int_send(self.sys, self.comp, r.seq, fr, c, 0, 1, p1, p2, p3, 0,
                                             int(la * 1e7), int(lo * 1e7), al, 0)
        return False

    def fly_mission(self, items, takeoff_alt):
        if not self.upload(items):
            raise RuntimeError("mission upload refused")
        self.arm_and_take_off(takeoff_alt)
        self.m.mav.mission_set_current_send(self.sys, self.comp, 1)
        if not self.set_mode("AUTO"):
            raise RuntimeError("AUTO refused")
        if not self.wait(lambda: not self.armed, 300):
            raise RuntimeError("still armed 300 s after AUTO started")

    def land(self):
        self.set_mode("LAND")
        if not self.wait(lambda: not self.armed, 120):
            raise RuntimeError("still armed 120 s after LAND")

    def write(self, path):
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t", "lat", "lon", "alt_rel", "n", "e", "vn", "ve", "vd", "mode", "armed", "seq"])
            w.writerows(self.rows)


def main():
    if len(sys.argv) != 4 or sys.argv[2] not in SCENARIOS:
        sys.exit("usage: fidelity_scenarios.py URL {%s} OUT.csv" % "|".join(SCENARIOS))
    url, scenario, out = sys.argv[1], sys.argv[2], sys.argv[3]
    try:
        f = Flight(url)
        if not f.wait(lambda: f.pos is not None and f.pos.lat != 0, 120):
            raise RuntimeError("no position within 120 s")
        f.origin = (f.pos.lat / 1e7, f.pos.lon / 1e7)
        f.wait(lambda: False, 2)
        rel = mavutil.mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT
        home = (16, f.origin[0], f.origin[1], 0, mavutil.mavlink.MAV_FRAME_GLOBAL, 0, 0, 0)

        def wp(cmd, dn, de, alt, p1=0, p3=0):
            la, lo = f.offset(dn, de)
            return (cmd, la, lo, alt, rel, p1, 0, p3)

        rtl = (20, 0, 0, 0, rel, 0, 0, 0)
        if scenario == "wind_goto":
            f.param("SIM_WIND_SPD", 5)
            f.param("SIM_WIND_DIR", 90)
        f.recording = True
        if scenario == "spline_path":
            f.fly_mission([home, wp(82, 50, 0, 12), wp(82, 80, 40, 15), wp(82, 40, 80, 12), wp(82, 0, 40, 12),
                           wp(16, 0, 0, 12), rtl], 12)
        elif scenario == "loiter_turns":
            f.fly_mission([home, wp(16, 20, 0, 12), wp(18, 60, 0, 12, p1=2, p3=20), wp(16, 0, 0, 12), rtl], 12)
        elif scenario == "wind_goto":
            f.arm_and_take_off(10)
            la, lo = f.offset(150, 0)
            f.m.mav.set_position_target_global_int_send(0, f.sys, f.comp,
                                                        mavutil.mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                                                        0b110111111000, int(la * 1e7), int(lo * 1e7), 10,
                                                        0, 0, 0, 0, 0, 0, 0, 0)
            f.wait(lambda: False, 40)
            f.land()
        f.write(out)
        print("%s: %d samples, %.1f s" % (scenario, len(f.rows), f.rows[-1][0] if f.rows else 0))
    except (RuntimeError, OSError) as e:
        sys.exit("%s: %s" % (scenario, e))


if __name__ == "__main__":
    main()
