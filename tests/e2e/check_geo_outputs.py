#!/usr/bin/python3
"""Checks a run folder's geo outputs with tools that are not standoff's own.

Usage: check_geo_outputs.py RUN_DIR NET_FILE

- sumo/fcd.xml parses with sumolib and lists the target and every UAV at every step;
- every lon/lat in timeseries.csv is what sumolib's convertXY2LonLat (pyproj) gives for its
  x/y, and the target's lies inside the network's original (OSM) boundary;
- tracks.geojson is valid GeoJSON (python3-geojson) with the features the contract lists.
Prints what is wrong and exits 1, or prints "ok".
"""
import csv
import json
import os
import sys

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import geojson  # noqa: E402
import sumolib  # noqa: E402

run_dir, net_file = sys.argv[1], sys.argv[2]
problems = []

entries = {}
for step in sumolib.xml.parse(os.path.join(run_dir, "sumo", "fcd.xml"), "timestep"):
    for v in step.vehicle or []:
        entries[v.id] = entries.get(v.id, 0) + 1
uavs = ["nmpc.uav0", "nmpc.uav1", "lvfg.uav0", "lvfg.uav1"]
if len(entries) != 5 or any(entries.get(u) != max(entries.values()) for u in uavs):
    problems.append(f"fcd.xml entries {entries}")

net = sumolib.net.readNet(net_file)
lon_min, lat_min, lon_max, lat_max = (float(v) for v in net._location["origBoundary"].split(","))
margin = 2e-4  # degrees, ~15-20 m: lanes lie beside the OSM ways, not on them
rows = list(csv.DictReader(open(os.path.join(run_dir, "timeseries.csv"))))
worst = 0.0
for row in rows:
    for prefix in ("", "target_", "est_"):
        x, y = float(row[prefix + "x"]), float(row[prefix + "y"])
        lon, lat = float(row[prefix + "lon"]), float(row[prefix + "lat"])
        if prefix == "est_" and row["lost"] == "1":
            continue
        want = net.convertXY2LonLat(x, y)
        worst = max(worst, abs(lon - want[0]), abs(lat - want[1]))
        if prefix == "target_" and not (lon_min - margin <= lon <= lon_max + margin and
                                        lat_min - margin <= lat <= lat_max + margin):
            problems.append(f"target at t={row['t']} lon/lat {lon},{lat} outside {lon_min},"
                            f"{lat_min},{lon_max},{lat_max}")
if worst > 1e-9:
    problems.append(f"lon/lat differ from sumolib's by up to {worst} degrees")
if not rows:
    problems.append("timeseries.csv has no rows")

text = open(os.path.join(run_dir, "tracks.geojson")).read()
collection = geojson.loads(text)
if not collection.is_valid:
    problems.append(f"tracks.geojson is not valid GeoJSON: {collection.errors()}")
features = json.loads(text)["features"]
kinds = sorted((f["properties"]["role"], f["properties"]["unit"]) for f in features)
want_kinds = sorted([("target", "standoff_target")] + [("uav", u) for u in uavs] +
                    [("estimate", u) for u in uavs])
if kinds != want_kinds:
    problems.append(f"tracks.geojson features {kinds}, want {want_kinds}")
for f in features:
    if f["geometry"]["type"] != "LineString" or len(f["geometry"]["coordinates"]) < 100:
        problems.append(f"feature {f['properties']} is not a long LineString")

print("\n".join(problems) if problems else "ok")
sys.exit(1 if problems else 0)
