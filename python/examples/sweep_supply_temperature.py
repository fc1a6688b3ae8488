"""Oil whip onset of the reference turbocharger against its oil supply temperature.

Runs the run-up of examples/turbocharger.toml (quick preset: about a minute per point on
2 cores) at POINTS supply temperatures between --t-min and --t-max, the oil supplied at that
temperature and the films starting at it, and plots the speed at which the rotor whips over
the temperature. Locally on a process pool, or on a Dask cluster with --scheduler ADDRESS
(docs/python.md: a Slurm cluster with dask-jobqueue).

    python python/examples/sweep_supply_temperature.py --points 5 --out whip_onset.png

Needs: pip install ./python matplotlib (and dask[distributed] for --scheduler).
"""

import argparse
import csv
from pathlib import Path

import numpy as np

import whirl

CASE = Path(__file__).resolve().parents[2] / "examples" / "turbocharger.toml"


def changes_for(temperatures_k):
    """One case per supply temperature, K: the supply and every film's starting oil."""
    return [
        {
            "thermal.supply_temperature": float(t),
            "film[*].fluid.temperature": float(t),
            "thrust[*].fluid.temperature": float(t),
        }
        for t in temperatures_k
    ]


def whip_onset_rpm(summary):
    """The whip onset speed of a run-up's summary, rev/min (None: no whip in the run)."""
    f_rot = summary.get("whip_onset_f_rot")
    if f_rot is None:
        return None
    return f_rot * summary["max_speed_rpm"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=5, help="supply temperatures (default 5)")
    ap.add_argument("--t-min", type=float, default=333.15, help="lowest, K (default 60 C)")
    ap.add_argument("--t-max", type=float, default=393.15, help="highest, K (default 120 C)")
    ap.add_argument("--preset", default="quick", help="quick (default) or seed")
    ap.add_argument("--workers", type=int, default=None, help="local processes")
    ap.add_argument("--scheduler", default=None, help="a Dask scheduler's address")
    ap.add_argument("--out", default="whip_onset.png", help="the plot (PNG); a .csv beside")
    args = ap.parse_args()

    temperatures = np.linspace(args.t_min, args.t_max, args.points)
    client = None
    if args.scheduler:
        from dask.distributed import Client

        client = Client(args.scheduler)
    results = whirl.sweep(
        CASE,
        changes_for(temperatures),
        client=client,
        function="runup",
        max_workers=args.workers,
        preset=args.preset,
    )

    rows = []
    for t, r in zip(temperatures, results):
        if "error" in r:
            print(f"{t - 273.15:6.1f} C: failed: {r['error']}")
            rows.append((t, None))
            continue
        onset = whip_onset_rpm(r["result"].summary)
        print(f"{t - 273.15:6.1f} C: whip onset {onset if onset is None else round(onset)} rpm")
        rows.append((t, onset))

    out = Path(args.out)
    with open(out.with_suffix(".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["supply_temperature_K", "whip_onset_rpm"])
        w.writerows([(t, "" if o is None else o) for t, o in rows])

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    found = [(t - 273.15, o) for t, o in rows if o is not None]
    if found:
        ax.plot(*zip(*found), "o-", label="whip onset")
    missing = [t - 273.15 for t, o in rows if o is None]
    if missing:
        ax.plot(missing, [0.0] * len(missing), "x", color="grey", label="no whip / failed")
    ax.set_xlabel("oil supply temperature (°C)")
    ax.set_ylabel("whip onset speed (rpm)")
    ax.set_title(f"Reference turbocharger, {args.preset} preset")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out} and {out.with_suffix('.csv')}")


if __name__ == "__main__":
    main()
