#!/usr/bin/env python3
"""A synthetic corridor with a known answer: reconstruct must recover a demand it did not see.

netgenerate builds a row of N signalised junctions (netgenerate --grid --grid.y-number 1, fringe
stubs attached), optionally with a one-way main road or with 3-leg junctions (some side stubs
removed). The true demand is random route flows between the fringe edges (duarouter routes
them), simulated by geh-report to give the turning counts that a field survey would have
measured; reconstruct then sees only the net, the sites and those counts, and geh-report
compares its scenario's simulation with them.

Prints one line of figures (GEH < 5 share, mean GEH, vehicles, inserted, teleports, wall seconds
of the reconstruction, calibration excluded) and writes them to OUT/result.json. With --check it
exits 5 when the issue's targets are missed (GEH < 5 on at least 99% of movement-intervals, mean
GEH at most 0.6, every vehicle inserted, no teleport).

With --scale it only times the reconstruction (calibration excluded) of such a net, or of an
N x N grid of signals (--grid), against random counts for every movement of every interval
(--hours 24: a day), and prints its wall seconds and peak memory: no known answer, no
simulation.

Usage: python3 bench/synthetic_corridor.py --bin build/bin --out /tmp/syn --signals 6 [--one-way]
       [--three-leg] [--seed 1] [--hours 1] [--seeds 1] [--check] [--reconstruct-option=--travel-time-shift]
       python3 bench/synthetic_corridor.py --bin build/bin --out /tmp/syn --signals 10 --grid --scale --hours 24
"""
import argparse
import csv
import json
import os
import random
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

PERIOD_BEGIN = 8 * 3600
INTERVAL = 900


def run(cmd, log):
    with open(log, "w") as out:
        rc = subprocess.call(cmd, stdout=out, stderr=subprocess.STDOUT)
    if rc not in (0, 5):  # 5: geh-report's acceptance, judged here instead
        sys.exit(f"synthetic_corridor: {' '.join(cmd)} failed with exit code {rc} (see {log})")
    return rc


def hhmm(seconds):
    return "%02d:%02d" % (seconds // 3600, seconds % 3600 // 60)


def timed(cmd, log):
    """Runs cmd like run(); returns its wall seconds and its own peak resident memory (MiB)."""
    t0 = time.monotonic()
    with open(log, "w") as out:
        child = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(child.pid, 0)
    seconds = time.monotonic() - t0
    rc = os.waitstatus_to_exitcode(status)
    if rc != 0:
        sys.exit(f"synthetic_corridor: {' '.join(cmd)} failed with exit code {rc} (see {log})")
    return seconds, usage.ru_maxrss / 1024.0  # ru_maxrss is in KiB on Linux


def build_net(args, out):
    base = os.path.join(out, "generated.net.xml")
    rows = str(args.signals) if args.grid else "1"
    run(["netgenerate", "--grid", "--grid.x-number", str(args.signals), "--grid.y-number", rows,
         "--grid.x-length", "250", "--grid.y-length", "250", "--grid.attach-length", "250", "--default-junction-type", "traffic_light",
         "--no-turnarounds", "true", "--seed", str(args.seed), *(["--lefthand"] if args.lefthand else []),
         "-o", base], os.path.join(out, "netgenerate.log"))
    root = ET.parse(base).getroot()
    signals = sorted((j for j in root.iter("junction") if j.get("type") == "traffic_light"),
                     key=lambda j: float(j.get("x")))
    ids = [j.get("id") for j in signals]
    edges = [e for e in root.iter("edge") if e.get("function") != "internal"]
    remove = []
    if args.one_way:  # the main road runs eastbound only (from the left to the right stub)
        xs = {j.get("id"): float(j.get("x")) for j in root.iter("junction")}
        main = set(ids) | {j.get("id") for j in root.iter("junction") if j.get("id").startswith(("left", "right"))}
        remove += [e.get("id") for e in edges if e.get("from") in main and e.get("to") in main
                   and xs[e.get("to")] < xs[e.get("from")]]
    if args.three_leg:  # every other junction loses its northern leg
        for k, j in enumerate(ids):
            if k % 2 == 1:
                remove += [e.get("id") for e in edges if {e.get("from"), e.get("to")} & {"top%d" % k}]
    net = os.path.join(out, "corridor.net.xml")
    if remove:
        run(["netconvert", "--sumo-net-file", base, "--remove-edges.explicit", ",".join(remove),
             "--no-turnarounds", "true", "-o", net], os.path.join(out, "netconvert.log"))
    else:
        shutil.copy(base, net)
    return net, ids


def fringe(net):
    root = ET.parse(net).getroot()
    ends = {j.get("id") for j in root.iter("junction") if j.get("type") == "dead_end"}
    x = {j.get("id"): float(j.get("x")) for j in root.iter("junction")}
    edges = [e for e in root.iter("edge") if e.get("function") != "internal"]
    entries = [e.get("id") for e in edges if e.get("from") in ends]
    exits = [e.get("id") for e in edges if e.get("to") in ends]
    return entries, exits, {e.get("id"): (e.get("from"), e.get("to")) for e in edges}, x


def true_demand(net, args, out):
    """Random flows between fringe edges: heavy main-road streams, lighter side streets."""
    rnd = random.Random(args.seed)
    entries, exits, ends, x = fringe(net)
    # Streams between the main road's ends and the side streets share out a fixed total, and
    # side streets trade with those at most three signals away, so that a long corridor is
    # not loaded beyond its capacity.
    share = min(1.0, 6.0 / args.signals)
    near = lambda a, b: abs(x[ends[a][0]] - x[ends[b][1]]) <= 3 * 250 + 1
    main = lambda e: ends[e][0].startswith(("left", "right")) or ends[e][1].startswith(("left", "right"))
    trips = ["<routes>"]
    # Each pair's rate is drawn once; from interval to interval it varies by up to 20%, as
    # counts of one peak hour do.
    rates = {}
    for a in entries:
        for b in exits:
            if ends[a][0] == ends[b][1]:
                continue  # back where it came from
            hourly = 200 if main(a) and main(b) else 30 * share if main(a) or main(b) else 10
            if not main(a) and not main(b) and (not near(a, b) or rnd.random() < 0.4):
                continue  # side-to-side pairs far apart, and some near ones, nobody drives
            rates[(a, b)] = hourly * rnd.uniform(0.3, 1.7)
    n = 0
    for k in range(args.hours * 4):
        begin = PERIOD_BEGIN + k * INTERVAL
        for (a, b), hourly in rates.items():
            number = int(round(hourly / 4 * rnd.uniform(0.8, 1.2)))
            if number:
                trips.append(f'  <flow id="f{n}" from="{a}" to="{b}" begin="{begin}" end="{begin + INTERVAL}" '
                             f'number="{number}" departLane="best" departSpeed="max"/>')
                n += 1
    trips.append("</routes>")
    with open(os.path.join(out, "truth.flows.xml"), "w") as f:
        f.write("\n".join(trips) + "\n")


def write_counts(ids, hours, path, begin, count):
    """A count row for every approach and movement of every site and interval; count(a, m) gives it."""
    with open(path, "w") as f:
        f.write("intersection,approach,movement,begin,end,count\n")
        for s in ids:
            for k in range(hours * 4):
                b = begin + k * INTERVAL
                for a in ("NB", "SB", "EB", "WB"):
                    for m in "LTR":
                        f.write(f"{s},{a},{m},{hhmm(b)},{hhmm(b + INTERVAL)},{count(a, m)}\n")


def write_sites(out, junctions):
    """OUT/sites.csv naming the signals S1, S2, ...; returns its path and the site ids."""
    ids = [f"S{k + 1}" for k in range(len(junctions))]
    sites = os.path.join(out, "sites.csv")
    with open(sites, "w") as f:
        f.write("intersection,junction\n" + "".join(f"{s},{j}\n" for s, j in zip(ids, junctions)))
    return sites, ids


def scale(args, out, rec):
    """--scale: the reconstruction alone, timed, on random counts."""
    net, junctions = build_net(args, out)
    sites, ids = write_sites(out, junctions)
    begin = PERIOD_BEGIN if args.hours < 24 else 0
    counts = os.path.join(out, "counts.csv")
    rnd = random.Random(args.seed)  # no known answer: main-road throughs heavier than the rest
    write_counts(ids, args.hours, counts, begin,
                 lambda a, m: rnd.randint(40, 120) if m == "T" and a in ("EB", "WB") else rnd.randint(0, 25))
    period = ["-b", hhmm(begin), "-e", "24:00" if args.hours >= 24 else hhmm(begin + args.hours * 3600)]
    seconds, peak = timed([rec, "--net", net, "--counts", counts, "--sites", sites, *period, *args.reconstruct_option,
                           "--out", os.path.join(out, "scenario")], os.path.join(out, "reconstruct.log"))
    fit = json.load(open(os.path.join(out, "scenario", "fit.json")))
    shape = f"{args.signals} x {args.signals} grid" if args.grid else f"{args.signals}-signal corridor"
    print(f"scale: {shape} ({len(ids)} signals), {args.hours} h of counts: reconstruct {seconds:.1f} s, "
          f"peak memory {peak:.0f} MiB, {fit['routes']['candidates']} candidate routes, {fit['vehicles']} vehicles")
    json.dump({"signals": len(ids), "grid": args.grid, "hours": args.hours, "reconstruct_seconds": round(seconds, 2),
               "peak_mib": round(peak, 1), "candidates": fit["routes"]["candidates"]},
              open(os.path.join(out, "result.json"), "w"), indent=2)


def counts_from_report(report, path):
    rows = list(csv.DictReader(open(os.path.join(report, "geh.csv"))))
    with open(path, "w") as f:
        f.write("intersection,approach,movement,begin,end,count\n")
        for r in rows:
            if r["begin"] == r["end"] or (r["begin"], r["end"]) == (rows[0]["begin"], rows[-1]["end"]):
                continue
            f.write(f"{r['intersection']},{r['approach']},{r['movement']},{r['begin']},{r['end']},"
                    f"{int(round(float(r['simulated'])))}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", default="build/bin")
    p.add_argument("--out", required=True)
    p.add_argument("--signals", type=int, default=6)
    p.add_argument("--one-way", action="store_true")
    p.add_argument("--three-leg", action="store_true")
    p.add_argument("--lefthand", action="store_true", help="vehicles drive on the left (netgenerate --lefthand)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--hours", type=int, default=1)
    p.add_argument("--seeds", type=int, default=1, help="simulation seeds of the final comparison")
    p.add_argument("--check", action="store_true")
    p.add_argument("--reconstruct-option", action="append", default=[], help="passed on to reconstruct (repeatable)")
    p.add_argument("--grid", action="store_true", help="an N x N grid of signals instead of a row (with --scale)")
    p.add_argument("--scale", action="store_true", help="only time the reconstruction, on random counts")
    args = p.parse_args()
    out = os.path.abspath(args.out)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
    os.environ["CROSSROADS_QUIET"] = "1"
    rec, geh = os.path.join(args.bin, "reconstruct"), os.path.join(args.bin, "geh-report")
    period = ["-b", hhmm(PERIOD_BEGIN), "-e", hhmm(PERIOD_BEGIN + args.hours * 3600)]
    if args.scale:
        return scale(args, out, rec)

    net, junctions = build_net(args, out)
    sites, ids = write_sites(out, junctions)

    # The truth: the scenario reconstruct makes of this net (its movements), with the true routes.
    write_counts(ids, args.hours, os.path.join(out, "dummy.csv"), PERIOD_BEGIN, lambda a, m: 1)
    truth = os.path.join(out, "truth")
    run([rec, "--net", net, "--counts", os.path.join(out, "dummy.csv"), "--sites", sites, *period, "--out", truth],
        os.path.join(out, "truth-reconstruct.log"))
    true_demand(net, args, out)
    run(["duarouter", "-n", os.path.join(truth, "net.net.xml"), "--route-files", os.path.join(out, "truth.flows.xml"),
         "-o", os.path.join(truth, "routes.rou.xml"), "--no-step-log", "true", "--ignore-errors", "true", "--seed", str(args.seed)],
        os.path.join(out, "duarouter.log"))
    run([geh, "--scenario", truth, "--out", os.path.join(out, "truth-report"), "--seeds", "1", "--seed", str(args.seed + 100)],
        os.path.join(out, "truth-report.log"))
    counts = os.path.join(out, "counts.csv")
    counts_from_report(os.path.join(out, "truth-report"), counts)

    # What the user would run, timed.
    t0 = time.monotonic()
    run([rec, "--net", net, "--counts", counts, "--sites", sites, *period, *args.reconstruct_option,
         "--out", os.path.join(out, "scenario")],
        os.path.join(out, "reconstruct.log"))
    seconds = time.monotonic() - t0
    run([geh, "--scenario", os.path.join(out, "scenario"), "--out", os.path.join(out, "report"), "--seeds", str(args.seeds)],
        os.path.join(out, "report.log"))
    s = json.load(open(os.path.join(out, "report", "summary.json")))
    fit = json.load(open(os.path.join(out, "scenario", "fit.json")))
    true_vehicles = len(ET.parse(os.path.join(truth, "routes.rou.xml")).getroot().findall("vehicle"))
    result = {"signals": args.signals, "one_way": args.one_way, "three_leg": args.three_leg, "seed": args.seed,
              "share_geh_below_5": s["share_geh_below_5"], "mean_geh": s["mean_geh"],
              "movement_intervals": s["movement_intervals"], "true_vehicles": true_vehicles,
              "fitted_vehicles": fit["vehicles"], "inserted": s["vehicles"]["inserted"], "backlog": s["vehicles"]["backlog"],
              "teleports": s.get("teleports"), "lefthand": args.lefthand, "chain": fit["main_road"]["chain"],
              "fallbacks": len(fit.get("fallbacks", [])), "reconstruct_seconds": round(seconds, 2)}
    json.dump(result, open(os.path.join(out, "result.json"), "w"), indent=2)
    print(f"synthetic corridor {args.signals} signals{' one-way' if args.one_way else ''}"
          f"{' 3-leg' if args.three_leg else ''}{' left-hand' if args.lefthand else ''} seed {args.seed}: GEH<5 {100 * result['share_geh_below_5']:.1f}% "
          f"of {result['movement_intervals']}, mean GEH {result['mean_geh']:.2f}, vehicles {result['fitted_vehicles']} "
          f"(true {true_vehicles}), inserted {result['inserted']}, never inserted {result['backlog']}, "
          f"teleports {result['teleports']}, chain {len(result['chain'])} of {args.signals}, "
          f"reconstruct {result['reconstruct_seconds']} s")
    if args.check:
        ok = (result["share_geh_below_5"] >= 0.99 and result["mean_geh"] <= 0.6 and not result["backlog"]
              and not result["teleports"] and len(result["chain"]) == args.signals)
        if not ok:
            print("synthetic_corridor: the known answer was not recovered (targets: GEH<5 >= 99%, mean GEH <= 0.6, "
                  "every vehicle inserted, no teleport, the whole chain)", file=sys.stderr)
            sys.exit(5)


if __name__ == "__main__":
    main()
