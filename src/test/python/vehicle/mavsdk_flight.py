#!/usr/bin/env python3
"""MAVSDK (the native `mavsdk` 4.x binding) flies one vehicle over TCP (run by MavsdkFlightTest).

Usage: mavsdk_flight.py PORT [SPEEDUP]
Connects as a ground station, asks for telemetry (ArduPilot streams nothing unasked), reads position, in_air,
armed, flight mode and battery, gets and sets parameters, waits until health_all_ok and is_armable (and, as AUTO
needs it on ArduCopter, until EKF_STATUS_REPORT says the EKF has an absolute position), uploads a mission with
mission_raw (home, take-off, 3 waypoints), arms, starts it, waits until is_mission_finished(), then returns
(action RTL) and waits until the vehicle is landed (landed state ON_GROUND) and disarmed near home. SPEEDUP
(default 1) is the vehicle's speed-up: every wait below is in vehicle seconds, divided by it. Works against
ArduCopter SITL as well as the embedded vehicle. Prints one line per step and the wall time; exits non-zero with
the reason on the first failure.
"""
import json
import math
import sys
import time

from mavsdk import ComponentType, Configuration, Mavsdk
from mavsdk.plugins.action import Action
from mavsdk.plugins.mavlink_direct import MavlinkDirect, MavlinkMessage
from mavsdk.plugins.mission_raw import MissionItem, MissionRaw
from mavsdk.plugins.param import Param
from mavsdk.plugins.telemetry import FlightMode, LandedState, Telemetry

PORT = int(sys.argv[1])
SPEEDUP = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
T0 = time.time()
REL = 3  # MAV_FRAME_GLOBAL_RELATIVE_ALT
NAV_WAYPOINT, NAV_TAKEOFF = 16, 22


def fail(msg):
    print("FAIL:", msg, flush=True)
    sys.exit(1)


def step(msg):
    print(f"[{time.time() - T0:6.1f}s] {msg}", flush=True)


def wait_for(what, cond, vehicle_s):
    """Polls cond() until true, for at most vehicle_s vehicle seconds (and 5 s of wall time at least)."""
    deadline = time.time() + max(5.0, vehicle_s / SPEEDUP)
    while time.time() < deadline:
        v = cond()
        if v:
            return v
        time.sleep(0.05)
    fail(f"{what}: not within {vehicle_s:g} s of vehicle time")


mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
result = mavsdk.add_any_connection(f"tcpout://127.0.0.1:{PORT}")
if int(result) != 0:
    fail(f"connection: {result}")
system = mavsdk.first_autopilot(20.0)
if system is None:
    fail("no autopilot discovered within 20 s")
step(f"autopilot {system.get_system_id()}: {system.autopilot_type().name}")

tel, param, action, mission = Telemetry(system), Param(system), Action(system), MissionRaw(system)
# ArduPilot streams nothing that is not asked for: MAVSDK's rates become SET_MESSAGE_INTERVAL requests
rate = 5.0
for name in ("position", "in_air", "landed_state", "battery", "home", "gps_info", "velocity_ned"):
    getattr(tel, f"set_rate_{name}")(rate)
direct = MavlinkDirect(system)
sys_id = system.get_system_id()


def message_interval(msg_id, hz):
    ack = direct.send_command(MavlinkMessage(
        message_name="COMMAND_LONG", target_system_id=sys_id, target_component_id=1, fields_json=json.dumps({
            "target_system": sys_id, "target_component": 1, "command": 511, "confirmation": 0, "param1": msg_id,
            "param2": 1e6 / hz, "param3": 0, "param4": 0, "param5": 0, "param6": 0, "param7": 0})))
    if json.loads(ack.fields_json).get("result") != 0:
        fail(f"SET_MESSAGE_INTERVAL({msg_id}) answered {ack.fields_json}")


# MAVSDK's health (and is_armable) comes from SYS_STATUS, for which Telemetry has no rate: asked for directly; so is
# EKF_STATUS_REPORT, which MAVSDK does not read (see below)
message_interval(1, rate)
message_interval(193, rate)
ekf_flags = [0]
direct.subscribe_message("EKF_STATUS_REPORT", lambda m, _: ekf_flags.__setitem__(0, json.loads(m.fields_json)["flags"]))

# ArduCopter sends GLOBAL_POSITION_INT with 0, 0 until its EKF has an origin: not a position
pos = wait_for("position", lambda: (lambda p: p if not math.isnan(p.latitude_deg) and (p.latitude_deg, p.longitude_deg)
                                    != (0, 0) else None)(tel.position()), 60)
step(f"position {pos.latitude_deg:.6f} {pos.longitude_deg:.6f} abs {pos.absolute_altitude_m:.1f} m "
     f"rel {pos.relative_altitude_m:.1f} m")
bat = wait_for("battery", lambda: (lambda b: b if b.voltage_v > 0 else None)(tel.battery()), 30)
step(f"battery {bat.voltage_v:.2f} V {bat.remaining_percent:.0f} %")
step(f"flight mode {tel.flight_mode().name}, armed {tel.armed()}, in air {tel.in_air()}")
if tel.armed() or tel.in_air():
    fail("armed or in the air before arming")

# parameters: a float and an integer read, set, read back, and restored (SITL keeps them in its eeprom)
wpnav = param.get_param_float("WPNAV_SPEED")
rtl_alt = param.get_param_int("RTL_ALT")
step(f"WPNAV_SPEED {wpnav:g}, RTL_ALT {rtl_alt}")
for name, value, get, put in (("RTL_ALT", rtl_alt + 500, param.get_param_int, param.set_param_int),
                              ("WPNAV_SPEED", wpnav - 200.0, param.get_param_float, param.set_param_float)):
    put(name, value)
    if abs(get(name) - value) > 1e-3:
        fail(f"{name} read back as {get(name)} after setting {value}")
put_back = ((param.set_param_int, "RTL_ALT", rtl_alt), (param.set_param_float, "WPNAV_SPEED", wpnav))
for put, name, value in put_back:
    put(name, value)
step(f"parameters set, read back and restored (RTL_ALT {rtl_alt + 500}, WPNAV_SPEED {wpnav - 200:g})")

health = wait_for("health_all_ok and is_armable",
                  lambda: (lambda h: h if tel.health_all_ok() and h.is_armable else None)(tel.health()), 120)
step(f"health all ok, armable (global position {health.is_global_position_ok}, home {health.is_home_position_ok})")
# is_armable is SYS_STATUS's pre-arm bit: ArduCopter's checks for the current mode (STABILIZE), which pass before its
# EKF uses GPS; AUTO needs that (EKF_STATUS_REPORT: absolute horizontal position, not in constant-position mode)
wait_for("EKF using GPS", lambda: ekf_flags[0] & 16 and not ekf_flags[0] & 128, 120)
step(f"EKF flags 0x{ekf_flags[0]:04x}: absolute position")
home = tel.home()
home_lat, home_lon = home.latitude_deg, home.longitude_deg
step(f"home {home_lat:.6f} {home_lon:.6f} abs {home.absolute_altitude_m:.1f} m")


def wp(seq, command, north_m, east_m, alt_m, p1=0.0):
    lat = home_lat + math.degrees(north_m / 6378137.0)
    lon = home_lon + math.degrees(east_m / (6378137.0 * math.cos(math.radians(home_lat))))
    return MissionItem(seq=seq, frame=REL, command=command, current=0, autocontinue=1, param1=p1,
                       x=int(round(lat * 1e7)), y=int(round(lon * 1e7)), z=alt_m, mission_type=0)


items = [
    MissionItem(seq=0, frame=0, command=NAV_WAYPOINT, current=1, autocontinue=1, x=int(round(home_lat * 1e7)),
                y=int(round(home_lon * 1e7)), z=home.absolute_altitude_m, mission_type=0),  # ArduPilot's home
    MissionItem(seq=1, frame=REL, command=NAV_TAKEOFF, current=0, autocontinue=1, z=10.0, mission_type=0),
    wp(2, NAV_WAYPOINT, 30, 0, 10),
    wp(3, NAV_WAYPOINT, 30, 30, 12),
    wp(4, NAV_WAYPOINT, 0, 30, 10),
]
mission.upload_mission(items)
back = mission.download_mission()
if len(back) != len(items) or [i.command for i in back] != [i.command for i in items]:
    fail(f"mission read back as {[i.command for i in back]}")
step(f"mission of {len(items)} items uploaded and read back")
if mission.is_mission_finished():
    fail("is_mission_finished() before the mission started")

action.arm()
wait_for("armed", tel.armed, 10)
step(f"armed in {tel.flight_mode().name}")
mission.start_mission()
wait_for("AUTO", lambda: tel.flight_mode() == FlightMode.MISSION, 10)
step("mission started (flight mode MISSION)")
wait_for("in the air", tel.in_air, 30)
step("in the air")
progress = []


def finished():
    p = mission.mission_progress()
    if not progress or progress[-1] != (p.current, p.total):
        progress.append((p.current, p.total))
    return mission.is_mission_finished()


wait_for("is_mission_finished", finished, 300)
step(f"mission finished; progress went {progress}; flight mode {tel.flight_mode().name}, in air {tel.in_air()}")
if not tel.in_air():
    fail("on the ground at the end of a mission without a landing")
action.return_to_launch()
wait_for("RTL", lambda: tel.flight_mode() == FlightMode.RETURN_TO_LAUNCH, 10)
step("returning (flight mode RETURN_TO_LAUNCH)")
wait_for("landed state ON_GROUND", lambda: tel.landed_state() == LandedState.ON_GROUND, 180)
step("landed state ON_GROUND")
wait_for("disarmed", lambda: not tel.armed(), 30)
p = tel.position()
north = math.radians(p.latitude_deg - home_lat) * 6378137.0
east = math.radians(p.longitude_deg - home_lon) * 6378137.0 * math.cos(math.radians(home_lat))
d = math.hypot(north, east)
step(f"landed and disarmed {d:.1f} m from home, flight mode {tel.flight_mode().name}")
if d > 3:
    fail(f"landed {d:.1f} m from home")
if not mission.is_mission_finished():
    fail("is_mission_finished() false after landing")
print(f"OK wall {time.time() - T0:.1f} s", flush=True)
mavsdk.destroy()
