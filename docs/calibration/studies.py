#!/usr/bin/env python3
"""Re-runs studies 1-9 of docs/calibration.md and prints their tables.

Usage (from the repository root, after `cargo build --release`):

    python3 docs/calibration/studies.py [path/to/rubgen] [--only N] > tables.md

Each row of studies 1-6 is one `rubgen simulate --json` run of the flexible
casing with its defaults, two runs at a time; study 7 is three `rubgen sweep
--json` runs per case (every speed afresh, a run-up and a run-down with
`--continuation`), one after another; study 8 is 168 `simulate` runs of the
eccentric casing; study 9 is 75 run-up sweeps (`--continuation up`), two
at a time. `--only N` runs study N alone. Standard library only.
"""
import json
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ARGS = sys.argv[1:]
ONLY = ARGS[ARGS.index("--only") + 1] if "--only" in ARGS else None
POSITIONAL = [a for i, a in enumerate(ARGS) if a != "--only" and (i == 0 or ARGS[i - 1] != "--only")]
RUBGEN = POSITIONAL[0] if POSITIONAL else "target/release/rubgen"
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


def sweep(args, direction=None, tag="study7"):
    """The per-speed entries of one `rubgen sweep --json`, speed order
    (`tag` names its output file, unique per concurrent sweep)."""
    cont = ["--continuation", direction] if direction else []
    out = f"/tmp/rubgen-{tag}-{direction or 'fresh'}.parquet"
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


def is_synchronous(f_hz, speed_hz):
    k = round(f_hz / speed_hz)
    return k >= 1 and abs(f_hz - k * speed_hz) < 0.5


def is_third_order(f_hz, speed_hz):
    k = round(3 * f_hz / speed_hz)
    return k >= 1 and k % 3 != 0 and abs(f_hz - k * speed_hz / 3) < 0.3


def rotor_1x(d, speed_hz):
    """The rotor's 1X amplitude, m (0 when 1X is not among its peaks)."""
    return max((p["amp_m"] for p in d["rotor_peaks"] if abs(p["freq_hz"] - speed_hz) < 0.5),
               default=0.0)


def paper_signature(speed_hz, d):
    """Whether a study 8 run shows the paper's section 3.4 signature at its
    speed (the V10 rows; the tests assert the first and the third):
    55 Hz, a period-3 family (every off-harmonic rotor peak above 1 % of 1X
    on the f/3 grid, at least two of them); 65 Hz, an off-synchronous
    largest rotor peak; 75 Hz, contact over half the time and every off-harmonic rotor peak
    below 5 % of 1X; 90 Hz, at least three off-harmonic rotor peaks above
    5 % of 1X (a cluster)."""
    if "breach" in d or d["regime"] == "no_rub":
        return False
    peaks = d["rotor_peaks"]
    one_x = rotor_1x(d, speed_hz)
    if one_x == 0.0:
        return speed_hz == 65 and not is_synchronous(peaks[0]["freq_hz"], speed_hz)
    off = lambda floor: [p for p in peaks if p["amp_m"] >= floor * one_x
                         and not is_synchronous(p["freq_hz"], speed_hz)]
    if speed_hz == 55:
        family = off(0.01)
        return len(family) >= 2 and all(is_third_order(p["freq_hz"], speed_hz) for p in family)
    if speed_hz == 65:
        return not is_synchronous(peaks[0]["freq_hz"], speed_hz)
    if speed_hz == 75:
        return d["contact_fraction"] > 0.5 and not off(0.05)
    return len(off(0.05)) >= 3


def largest_off_harmonic(d, speed_hz, none):
    """The largest off-harmonic rotor peak as " Hz:% of 1X" (" Hz:mm, no 1X"
    when 1X is not among the peaks), or `none` when every peak is a
    harmonic."""
    one_x = rotor_1x(d, speed_hz)
    off = [p for p in d["rotor_peaks"] if not is_synchronous(p["freq_hz"], speed_hz)]
    if not off:
        return none
    if one_x > 0.0:
        return f" {off[0]['freq_hz']:.1f}:{100 * off[0]['amp_m'] / one_x:.0f}%"
    return f" {off[0]['freq_hz']:.1f}:{1e3 * off[0]['amp_m']:.1f} mm, no 1X"


def study8_cell(speed_hz, d):
    """Periodicity, the largest off-harmonic rotor peak (Hz and % of 1X)
    and a tick where the paper's signature shows."""
    if "breach" in d:
        return f"breach {d['breach']} s"
    if d["regime"] == "no_rub":
        return "no rub"
    label = d["periodicity_label"].replace("quasi-periodic", "qp").replace("irregular", "irr")
    label = label.replace("period-", "p")
    largest = largest_off_harmonic(d, speed_hz, none="")
    return f"{label}{largest}{' ✓' if paper_signature(speed_hz, d) else ''}"


def study8():
    """The eccentric casing over contact stiffness and unbalance."""
    speeds = [55, 65, 75, 90]
    keys = []
    for k in ["1e6", "2e6", "3e6", "3.5e6", "4e6", "5e6", "1e7"]:
        for u in [0.1, 0.125, 0.15, 0.2, 0.25, 0.3]:
            keys.append((k, u))
    jobs = []
    for k, u in keys:
        for s in speeds:
            args = runs(k, 0.02, u, "rest", s, eccentricity_m=0.005)
            args[args.index("--duration-s") + 1] = "12"
            jobs.append(args + ["--breach-penetration-m", "0.05"])
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(simulate, jobs))
    print("Study 8:")
    for i, (k, u) in enumerate(keys):
        cells = [study8_cell(s, results[4 * i + j]) for j, s in enumerate(speeds)]
        print(f"| {k} | {u:g} | " + " | ".join(cells) + " |")
    print()


PAPER_BAND_HZ = (76.0, 83.0)


def in_paper_band(f_hz):
    return PAPER_BAND_HZ[0] <= f_hz <= PAPER_BAND_HZ[1]


def v9_signature(speed_hz, d):
    """Whether a run shows the paper's section 3.2 signature at its speed
    (the V9 rows), with the paper's asynchronous frequencies read as the
    76-83 Hz band: 70 Hz, intermittent contact with an off-harmonic rotor
    peak in the band above a tenth of 1X; 80 Hz, continuous contact, 1X the
    largest rotor peak and an off-harmonic one in the band above 5 % of it;
    100 Hz, the largest rotor peak off-harmonic and in the band, with the
    rub force above the unbalance force."""
    if d["regime"] == "no_rub":
        return False
    peaks, one_x = d["rotor_peaks"], rotor_1x(d, speed_hz)
    band = [p for p in peaks if in_paper_band(p["freq_hz"])
            and not is_synchronous(p["freq_hz"], speed_hz)]
    if speed_hz == 70:
        return (d["contact_fraction"] < 1.0 and one_x > 0.0
                and any(p["amp_m"] >= 0.1 * one_x for p in band))
    if speed_hz == 80:
        return (d["contact_fraction"] >= 0.99 and one_x > 0.0 and peaks[0]["amp_m"] == one_x
                and any(p["amp_m"] >= 0.05 * one_x for p in band))
    return (bool(band) and peaks[0] is band[0]
            and d["rub_to_unbalance_force_ratio"] > 1.0)


def study9_cell(entry):
    """Contact fraction, whirl, the largest off-harmonic rotor peak (Hz and
    % of 1X, or mm when 1X is not among the peaks) and a tick where the
    paper's V9 signature shows."""
    speed_hz = entry["speed_hz"]
    if entry["status"] != "ok":
        return "breach" if "breach" in entry["failure"] else entry["failure"]
    d = entry["summary"]
    if d["regime"] == "no_rub":
        return "no rub"
    largest = largest_off_harmonic(d, speed_hz, none=" sync")
    tick = " ✓" if v9_signature(speed_hz, d) else ""
    return f"{d['contact_fraction']:.2f} {d['whirl_direction'][0]}{largest}{tick}"


def study9():
    """Run-ups (the rubbing branch, study 7) over contact stiffness,
    friction and unbalance: the V9 rows at 70, 80 and 100 Hz."""
    keys = [(k, mu, u) for u in [0.15, 0.2, 0.25]
            for k in ["1e6", "1.5e6", "2e6", "3e6", "5e6"]
            for mu in [0.01, 0.015, 0.02, 0.025, 0.03]]
    def one(key):
        k, mu, u = key
        args = ["--from-hz", "40", "--to-hz", "100", "--step-hz", "5",
                "--contact-stiffness-n-per-m", k, "--friction", str(mu),
                "--unbalance-kgm", str(u), "--breach-penetration-m", "0.05"]
        return {e["speed_hz"]: e for e in sweep(args, "up", tag=f"{k}-{mu}-{u}")}
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(one, keys))
    print("Study 9:")
    for (k, mu, u), by_speed in zip(keys, results):
        cells = [study9_cell(by_speed[s]) for s in (70.0, 80.0, 100.0)]
        print(f"| {u:g} | {k} | {mu:g} | " + " | ".join(cells) + " |")
    print()


def main():
    if ONLY is not None:
        {"7": study7, "8": study8, "9": study9}.get(
            ONLY, lambda: sys.exit(f"--only {ONLY}: 7, 8 or 9"))()
        return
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
    study8()
    study9()


if __name__ == "__main__":
    main()
