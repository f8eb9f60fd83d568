#!/usr/bin/env python3
"""pymavlink interoperability check of one embedded vehicle (run by PymavlinkInteropTest).

Usage: interop.py PORT EXPECTED_SYSID
Heartbeat, full parameter download, GUIDED arm, take-off to 10 m, upload of a 5-waypoint mission built from
pymavlink's own MISSION_ITEM_INT messages, AUTO, MISSION_ITEM_REACHED for every waypoint, RTL, landing and disarm
within a few metres of home. Prints one line per step; exits non-zero with the reason on the first failure.
"""
import math
import sys
import time

from pymavlink import mavutil

port, want_sys = int(sys.argv[1]), int(sys.argv[2])
T0 = time.time()


def fail(msg):
    print("FAIL:", msg, flush=True)
    sys.exit(1)


def step(msg):
    print(f"[{time.time() - T0:6.1f}s] {msg}", flush=True)


m = mavutil.mavlink_connection(f"tcp:127.0.0.1:{port}", source_system=255, source_component=190)
hb = m.wait_heartbeat(timeout=20)
if hb is None:
    fail("no heartbeat")
if m.target_system != want_sys:
    fail(f"system id {m.target_system}, expected {want_sys}")
if hb.type != mavutil.mavlink.MAV_TYPE_QUADROTOR or hb.autopilot != mavutil.mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA:
    fail(f"heartbeat type {hb.type} autopilot {hb.autopilot}")
step(f"heartbeat from system {m.target_system}, mode {m.flightmode}")
S, C = m.target_system, m.target_component

# full parameter download
m.param_fetch_all()
count, seen, deadline = None, set(), time.time() + 60
while time.time() < deadline:
    r = m.recv_match(type="PARAM_VALUE", blocking=True, timeout=5)
    if r is None:
        break
    count = r.param_count
    seen.add(r.param_index)
    if len(seen) == count:
        break
if count is None or len(seen) != count:
    fail(f"parameter download incomplete: {len(seen)} of {count}")
if m.params.get("WPNAV_SPEED") != 1000.0:
    fail(f"WPNAV_SPEED = {m.params.get('WPNAV_SPEED')}")
step(f"downloaded all {count} parameters")

m.mav.request_data_stream_send(S, C, mavutil.mavlink.MAV_DATA_STREAM_ALL, 10, 1)
state = {"g": None, "reached": [], "armed": False, "mode": None}


def pump(timeout=0.5):
    r = m.recv_match(blocking=True, timeout=timeout)
    if r is None:
        return
    t = r.get_type()
    if t == "GLOBAL_POSITION_INT":
        state["g"] = r
    elif t == "MISSION_ITEM_REACHED":
        state["reached"].append(r.seq)
    elif t == "HEARTBEAT" and r.get_srcSystem() == S:
        state["armed"] = bool(r.base_mode & mavutil.mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        state["mode"] = r.custom_mode


def wait(pred, timeout, what):
    end = time.time() + timeout
    while time.time() < end:
        pump()
        if pred():
            return
    fail("timed out waiting for " + what)


wait(lambda: state["g"] is not None and state["g"].lat != 0, 30, "position")
home = (state["g"].lat / 1e7, state["g"].lon / 1e7)
modes = m.mode_mapping()

end = time.time() + 60
while time.time() < end:
    m.set_mode(modes["GUIDED"])
    pump(0.3)
    if state["mode"] == modes["GUIDED"]:
        break
if state["mode"] != modes["GUIDED"]:
    fail("GUIDED not accepted")
end = time.time() + 60
while not state["armed"] and time.time() < end:
    m.arducopter_arm()
    t = time.time() + 2
    while time.time() < t and not state["armed"]:
        pump(0.2)
if not state["armed"]:
    fail("could not arm")
step("armed in GUIDED")
m.mav.command_long_send(S, C, mavutil.mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 0, 10)
wait(lambda: state["g"].relative_alt >= 9700, 60, "take-off to 10 m")
step("at 10 m")


def offset(dn, de):
    return (home[0] + dn / 111319.5, home[1] + de / (111319.5 * math.cos(math.radians(home[0]))))


pts = [(30, 0), (30, 30), (0, 30), (-20, 10), (0, 0)]
frame = mavutil.mavlink.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT
items = [mavutil.mavlink.MAVLink_mission_item_int_message(S, C, 0, mavutil.mavlink.MAV_FRAME_GLOBAL_INT,
         mavutil.mavlink.MAV_CMD_NAV_WAYPOINT, 0, 1, 0, 0, 0, 0, int(home[0] * 1e7), int(home[1] * 1e7), 0)]
for i, (dn, de) in enumerate(pts):
    la, lo = offset(dn, de)
    items.append(mavutil.mavlink.MAVLink_mission_item_int_message(S, C, i + 1, frame, mavutil.mavlink.MAV_CMD_NAV_WAYPOINT,
                 0, 1, 0, 0, 0, 0, int(la * 1e7), int(lo * 1e7), 12))
m.mav.mission_count_send(S, C, len(items), mavutil.mavlink.MAV_MISSION_TYPE_MISSION)
end = time.time() + 30
while True:
    r = m.recv_match(type=["MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"], blocking=True, timeout=5)
    if r is None or time.time() > end:
        fail("mission upload stalled")
    if r.get_type() == "MISSION_ACK":
        if r.type != mavutil.mavlink.MAV_MISSION_ACCEPTED:
            fail(f"mission rejected: {r.type}")
        break
    m.mav.send(items[r.seq])
step(f"uploaded {len(items) - 1} waypoints")
# read it back
m.waypoint_request_list_send()
r = m.recv_match(type="MISSION_COUNT", blocking=True, timeout=10)
if r is None or r.count != len(items):
    fail(f"mission count read back {r and r.count}")

m.waypoint_set_current_send(1)
m.set_mode(modes["AUTO"])
wait(lambda: state["mode"] == modes["AUTO"], 10, "AUTO")
step("AUTO")
wait(lambda: all(s in state["reached"] for s in range(1, len(items))), 240, "MISSION_ITEM_REACHED for every waypoint")
step(f"reached {sorted(set(state['reached']))}")
m.set_mode(modes["RTL"])
wait(lambda: state["mode"] == modes["RTL"], 10, "RTL")
wait(lambda: not state["armed"], 240, "landing and disarm")
g = state["g"]
dn = (g.lat / 1e7 - home[0]) * 111319.5
de = (g.lon / 1e7 - home[1]) * 111319.5 * math.cos(math.radians(home[0]))
dist = math.hypot(dn, de)
if dist > 3 or g.relative_alt > 500:
    fail(f"landed {dist:.1f} m from home at {g.relative_alt / 1000:.1f} m")
step(f"landed and disarmed {dist:.2f} m from home")
print("OK", flush=True)
