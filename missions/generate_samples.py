#!/usr/bin/env python3
"""Regenerates the sample missions of this folder (python3, standard library only).

Every sample is laid out in local East-North metres around the default home, 39.482 N 0.346 W (Valencia,
on land), and converted exactly to WGS84 through ECEF. Altitudes are metres above home (frame 3).
Run from anywhere: python3 missions/generate_samples.py
"""
import math
import os

HOME = (39.482, -0.346)
A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)
HERE = os.path.dirname(os.path.abspath(__file__))

WAYPOINT, TAKEOFF, LAND, RTL, SPLINE, LOITER_TIME, CHANGE_SPEED = 16, 22, 21, 20, 82, 19, 178


def ecef(lat, lon, h):
    la, lo = math.radians(lat), math.radians(lon)
    n = A / math.sqrt(1 - E2 * math.sin(la) ** 2)
    return ((n + h) * math.cos(la) * math.cos(lo), (n + h) * math.cos(la) * math.sin(lo),
            (n * (1 - E2) + h) * math.sin(la))


def geo(x, y, z):
    p = math.hypot(x, y)
    lon = math.atan2(y, x)
    lat = math.atan2(z, p * (1 - E2))
    for _ in range(20):
        n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
        lat = math.atan2(z + E2 * n * math.sin(lat), p)
    return math.degrees(lat), math.degrees(lon)


def at(east, north):
    """WGS84 lat, lon of a point east/north metres from HOME on the ellipsoid's tangent plane."""
    la, lo = math.radians(HOME[0]), math.radians(HOME[1])
    x0, y0, z0 = ecef(HOME[0], HOME[1], 0)
    dx = -math.sin(lo) * east - math.sin(la) * math.cos(lo) * north
    dy = math.cos(lo) * east - math.sin(la) * math.sin(lo) * north
    dz = math.cos(la) * north
    lat, lon = geo(x0 + dx, y0 + dy, z0 + dz)
    return round(lat, 8), round(lon, 8)


def write_waypoints(path, home_en, items):
    """items: (command, p1, p2, p3, p4, east, north, alt); east/north None = no position."""
    lat, lon = at(*home_en)
    lines = ["QGC WPL 110", "\t".join(["0", "1", "0", "16", "0", "0", "0", "0", f"{lat:.8f}", f"{lon:.8f}", "0", "1"])]
    for i, (cmd, p1, p2, p3, p4, e, n, alt) in enumerate(items, start=1):
        frame = 2 if cmd == CHANGE_SPEED else 3
        la, lo = (0.0, 0.0) if e is None else at(e, n)
        lines.append("\t".join([str(i), "0", str(frame), str(cmd), fmt(p1), fmt(p2), fmt(p3), fmt(p4),
                                f"{la:.8f}", f"{lo:.8f}", fmt(alt), "1"]))
    with open(os.path.join(HERE, path), "w") as f:
        f.write("\n".join(lines) + "\n")


def fmt(v):
    return ("%f" % v).rstrip("0").rstrip(".") if v != int(v) else str(int(v))


def wp(e, n, alt, hold=0):
    return (WAYPOINT, hold, 0, 0, 0, e, n, alt)


def single_square():
    items = [(TAKEOFF, 0, 0, 0, 0, None, None, 20)]
    items += [wp(0, 100, 20), wp(-100, 100, 20), wp(-100, 0, 20), wp(0, 0, 20)]
    items += [(LAND, 0, 0, 0, 0, 0, 0, 0)]
    write_waypoints("single-square.waypoints", (0, 0), items)


def single_triangle_rtl():
    items = [(TAKEOFF, 0, 0, 0, 0, None, None, 15)]
    items += [wp(-150, 0, 15), wp(-75, 130, 20, hold=2), wp(0, 0, 25)]
    items += [(RTL, 0, 0, 0, 0, None, None, 0)]
    write_waypoints("single-triangle-rtl.waypoints", (0, 0), items)


def single_spline_circle():
    items = [(TAKEOFF, 0, 0, 0, 0, None, None, 12)]
    for k in range(9):
        a = 2 * math.pi * k / 8
        items.append((SPLINE, 0, 0, 0, 0, round(-60 + 60 * math.cos(a), 2), round(60 * math.sin(a), 2), 12))
    write_waypoints("single-spline-circle.waypoints", (0, 0), items)


def single_survey():
    items = [(TAKEOFF, 0, 0, 0, 0, None, None, 25), (CHANGE_SPEED, 1, 4, -1, 0, None, None, 0)]
    for k in range(4):
        x = -30 * k
        items += [wp(x, 20, 25), wp(x, 140, 25)] if k % 2 == 0 else [wp(x, 140, 25), wp(x, 20, 25)]
    items += [(LOITER_TIME, 5, 0, 0, 0, -90, 20, 25), (LAND, 0, 0, 0, 0, -90, 20, 0)]
    write_waypoints("single-survey.waypoints", (0, 0), items)


def ten():
    """Ten UAVs in parallel 20 m lanes going west from home; each flies a thin loop inside its own lane."""
    for i in range(10):
        x = -20.0 * i
        alt = 10 + 2 * i
        items = [(TAKEOFF, 0, 0, 0, 0, None, None, alt), wp(x, 150, alt), wp(x - 8, 150, alt), wp(x - 8, 20, alt),
                 (LAND, 0, 0, 0, 0, x - 8, 20, 0)]
        write_waypoints(os.path.join("ten", f"uav-{i + 1:02d}.waypoints"), (x, 0), items)


def loadtest():
    """The paper's section 4 path: straight north, 3000 m at 5 m, i.e. 5 minutes at 10 m/s."""
    items = [(TAKEOFF, 0, 0, 0, 0, None, None, 5), (CHANGE_SPEED, 1, 10, -1, 0, None, None, 0), wp(0, 3000, 5),
             (LAND, 0, 0, 0, 0, 0, 3000, 0)]
    write_waypoints("loadtest-straight.waypoints", (0, 0), items)


def kml():
    def coords(points):
        return "\n".join(f"            {at(e, n)[1]:.8f},{at(e, n)[0]:.8f},{alt:g}" for e, n, alt in points)

    north = [(-300, 200, 0), (-300, 320, 15), (-380, 320, 15), (-380, 200, 15)]
    west = [(-450, 0, 0), (-450, 80, 20), (-560, 80, 20), (-560, -40, 20), (-450, -40, 20)]
    south = [(-300, -200, 0), (-300, -320, 25), (-400, -320, 25)]
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2" xmlns:gx="http://www.google.com/kml/ext/2.2">
  <Document>
    <name>Three UAVs around the default home</name>
    <Folder>
      <name>Planned missions</name>
      <Placemark>
        <name>north-loop</name>
        <LineString>
          <altitudeMode>relativeToGround</altitudeMode>
          <coordinates>
{coords(north)}
          </coordinates>
        </LineString>
      </Placemark>
      <Placemark>
        <name>west-box</name>
        <LineString>
          <altitudeMode>relativeToGround</altitudeMode>
          <coordinates>
{coords(west)}
          </coordinates>
        </LineString>
      </Placemark>
    </Folder>
    <Placemark>
      <name>south-leg</name>
      <MultiGeometry>
        <LineString>
          <altitudeMode>relativeToGround</altitudeMode>
          <coordinates>
{coords(south)}
          </coordinates>
        </LineString>
      </MultiGeometry>
    </Placemark>
  </Document>
</kml>
"""
    with open(os.path.join(HERE, "three-uavs.kml"), "w") as f:
        f.write(text)


if __name__ == "__main__":
    single_square()
    single_triangle_rtl()
    single_spline_circle()
    single_survey()
    ten()
    loadtest()
    kml()
