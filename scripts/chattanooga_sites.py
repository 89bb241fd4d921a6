#!/usr/bin/env python3
"""The Chattanooga corridor's sites file from its intersections.csv (gridsmart_id, osm_node_id,
synchro_intid), the sites file of mk/packs.mk: intersection,osm_node,signal_id (--no-signal-id:
intersection,osm_node). Shared by mk/packs.mk, bench/, scripts/golden.sh and tests/cli/eval.cmake.
Usage: chattanooga_sites.py INTERSECTIONS.csv OUT.csv [--no-signal-id]"""
import csv
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
signal = "--no-signal-id" not in sys.argv[3:]
with open(sys.argv[2], "w") as out:
    out.write("intersection,osm_node,signal_id\n" if signal else "intersection,osm_node\n")
    for r in rows:
        out.write(f"{r['gridsmart_id']},{r['osm_node_id']},{r['synchro_intid']}\n" if signal
                  else f"{r['gridsmart_id']},{r['osm_node_id']}\n")
