#!/usr/bin/env python3
"""Re-runs studies 1-7 of docs/calibration.md and prints their tables.

Usage (from the repository root, after `cargo build --release`):

    python3 docs/calibration/studies.py [path/to/rubgen] > tables.md

Each row of studies 1-6 is one `rubgen simulate --json` run of the flexible
casing with its defaults, two runs at a time; study 7 is three `rubgen sweep
--json` runs per case (every speed afresh, a run-up and a run-down with
`--continuation`), one after another. Standard library only.
"""
import json
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

RUBGEN = sys.argv[1] if len(sys.argv) > 1 else "target/release/rubgen"
SPEEDS_HZ = [47, 60, 70, 80, 100]


def simulate(args):
    """The run's JSON summary, or {"breach": time} for a casing breach."""
    p = subprocess.run([RUBGEN, "simulate", *args, "--json"], capture_output=True, text=True)
    if p.returncode == 0:
        return json.loads(p.stdout)
    m = re.search(r"casing breach at t = ([0-9.]+) s", p.stderr)
    if not m:
        sys.exit(f"rubgen simulate {' '.join(args)} failed: {p.stderr.strip()}")
    return {"breach": m.group(1)}


def row(key, d, peaks=3):
    """One table row: the run's key columns, then regime ... the `peaks`
    largest rotor peaks."""
    if "breach" in d:
        return f"| {key} | casing breach at {d['breach']} s |  |  |  |  |"
    peaks = " ".join(f"{p['freq_hz']:.1f}:{1e3 * p['amp_m']:.2f}" for p in d["rotor_peaks"][:peaks])
    return (
        f"| {key} | {d['regime']} | {d['contact_fraction']:.2f} | "
        f"{d['rub_to_unbalance_force_ratio']:.2f} | {d['periodicity_label']} | "
        f"{d['max_nodes_in_contact']} | {peaks} |"
    )


def soft_row(key, d):
    """A study 5 or 6 row: regime ... impacts per revolution, force ratio,
    whirl, largest penetration, the four largest rotor and casing peaks."""
    if "breach" in d:
        return f"| {key} | casing breach at {d['breach']} s |  |  |  |  |  |  |  |"
    def peaks(name):
        return " ".join(f"{p['freq_hz']:.1f}:{1e3 * p['amp_m']:.2f}" for p in d[name][:4])
    return (
        f"| {key} | {d['regime']} | {d['contact_fraction']:.2f} | "
        f"{d['impacts_per_rev']:.2f} | {d['rub_to_unbalance_force_ratio']:.2f} | "
        f"{d['whirl_direction']} | "
        f"{1e3 * d['max_penetration_m']:.1f} | {peaks('rotor_peaks')} | {peaks('casing_peaks')} |"
    )


def runs(contact_stiffness, mu, u, start, speed_hz, eccentricity_m=0.0):
    return [
        "--speed-hz", str(speed_hz), "--unbalance-kgm", str(u), "--friction", str(mu),
        "--contact-stiffness-n-per-m", contact_stiffness, "--start", start, "--duration-s", "4",
        "--eccentricity-m", str(eccentricity_m),
    ]


def sweep(args, direction=None):
    """The per-speed entries of one `rubgen sweep --json`, speed order."""
    cont = ["--continuation", direction] if direction else []
    out = f"/tmp/rubgen-study7-{direction or 'fresh'}.parquet"
    p = subprocess.run(
        [RUBGEN, "sweep", *args, *cont, "--out", out, "--json"], capture_output=True, text=True
    )
    if p.returncode != 0:
        sys.exit(f"rubgen sweep {' '.join(args)} failed: {p.stderr.strip()}")
    return json.loads(p.stdout)["speeds"]


def sweep_cell(entry):
    """One sweep speed as regime, contact fraction, whirl, largest rotor
    peaks (or the breach)."""
    if entry["status"] != "ok":
        m = re.search(r"casing breach at t = ([0-9.]+) s", entry["failure"])
        return f"breach at {m.group(1)} s" if m else entry["failure"]
    d = entry["summary"]
    peaks = " ".join(f"{p['freq_hz']:.1f}:{1e3 * p['amp_m']:.2f}" for p in d["rotor_peaks"][:2])
    return f"{d['regime']} {d['contact_fraction']:.2f} {d['whirl_direction']} {peaks}"


def study7():
    """Branch following: each case swept afresh, up and down."""
    cases = [
        ("defaults", ["--from-hz", "30", "--to-hz", "100", "--step-hz", "5"]),
        (
            "k_c 2e6, 0.2 kg·m, 50 mm bound",
            ["--from-hz", "40", "--to-hz", "100", "--step-hz", "5",
             "--contact-stiffness-n-per-m", "2e6", "--unbalance-kgm", "0.2",
             "--breach-penetration-m", "0.05"],
        ),
    ]
    print("Study 7:")
    for name, args in cases:
        fresh, up, down = sweep(args), sweep(args, "up"), sweep(args, "down")
        for f, u, d in zip(fresh, up, down):
            print(f"| {name} | {f['speed_hz']:g} | {sweep_cell(f)} | {sweep_cell(u)} | {sweep_cell(d)} |")
    print()


def main():
    jobs = []
    for mu in [0.02, 0.05, 0.1]:
        for u in [0.02, 0.05, 0.1, 0.25]:
            for s in SPEEDS_HZ:
                jobs.append(("1", f"{s} | {u:g} | {mu:g}", runs("1e7", mu, u, "rest", s)))
    for k in ["1e6", "2e6"]:
        for mu in [0.02, 0.05, 0.1]:
            for u in [0.1, 0.25]:
                for s in SPEEDS_HZ:
                    jobs.append(("2", f"{k} | {s} | {u:g} | {mu:g}", runs(k, mu, u, "linear", s)))
    for k in ["1e7", "3e6"]:
        for mu in [0.02, 0.05]:
            for u in [0.3, 0.4]:
                for s in SPEEDS_HZ:
                    jobs.append(("3", f"{k} | {s} | {u:g} | {mu:g}", runs(k, mu, u, "auto", s)))
    for start in ["auto", "rest"]:
        for s in [55, 65, 75, 90]:
            key = f"{s} | {start}"
            jobs.append(("4", key, runs("1e7", 0.02, 0.25, start, s, eccentricity_m=0.005)))
    for s in [30, 47, 60, 70, 80, 90, 100]:
        args = runs("1e6", 0.02, 0.25, "rest", s)
        args[args.index("--duration-s") + 1] = "15"
        jobs.append(("5", f"{s}", args + ["--breach-penetration-m", "0.05"]))
    for k in ["2e6", "3e6"]:
        for u in [0.15, 0.2, 0.25]:
            for s in [47, 70, 80, 100]:
                args = runs(k, 0.02, u, "rest", s)
                args[args.index("--duration-s") + 1] = "10"
                jobs.append(("6", f"{k} | {u:g} | {s}", args + ["--breach-penetration-m", "0.05"]))
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(lambda j: simulate(j[2]), jobs))
    for study in ["1", "2", "3", "4", "5", "6"]:
        print(f"Study {study}:")
        for (s, key, _), d in zip(jobs, results):
            if s == study and study in ("5", "6"):
                print(soft_row(key, d))
            elif s == study:
                print(row(key, d, peaks=5 if study == "4" else 3))
        print()
    study7()


if __name__ == "__main__":
    main()
