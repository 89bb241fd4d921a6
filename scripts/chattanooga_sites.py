#!/usr/bin/env python3
"""The Chattanooga corridor's sites file from its intersections.csv (gridsmart_id, osm_node_id,
synchro_intid), the sites file of mk/packs.mk: intersection,osm_node,signal_id (--no-signal-id:
intersection,osm_node). With --junction COLUMN the sites name junctions of a given net instead:
intersection,junction,signal_id, the junction ids taken from COLUMN (sumo_junction_id_chatt_net
for Real-Twin's sumo/chatt.net.xml, osm_node_id for sumo/chatt_netconvert_from_osm.net.xml; see
docs/corridor.md). Shared by mk/packs.mk, bench/, scripts/golden.sh and tests/cli/eval.cmake.
Usage: chattanooga_sites.py INTERSECTIONS.csv OUT.csv [--no-signal-id] [--junction COLUMN]"""
import csv
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
options = sys.argv[3:]
signal = "--no-signal-id" not in options
junction = options[options.index("--junction") + 1] if "--junction" in options else None
key, column = ("junction", junction) if junction else ("osm_node", "osm_node_id")
with open(sys.argv[2], "w") as out:
    out.write(f"intersection,{key},signal_id\n" if signal else f"intersection,{key}\n")
    for r in rows:
        out.write(f"{r['gridsmart_id']},{r[column]},{r['synchro_intid']}\n" if signal
                  else f"{r['gridsmart_id']},{r[column]}\n")
