#!/usr/bin/env python3
"""Haff's-law error against run time for the two DSMC collision schemes.

Sweeps parcels per cell and the time step (nu dt) for modifiedNanbu and
noTimeCounter on the homogeneous cooling box of tests/test_dsmc_haff.py
(periodic, gas off, e given), runs each case through dsmcCloudFoam up to
t = 10 tau, and writes into studies/results/:
  haff_convergence.json   every run (parameters, errors, wall time)
  haff_convergence.md     the same as a Markdown table
  haff_convergence.png    max |T/T_Haff - 1| against wall time

Usage (from the repository, after `. etc/bashrc`):
  python studies/haff_convergence.py                 # full sweep (about a minute on 2 cores)
  python studies/haff_convergence.py --small         # a few minutes
  python studies/haff_convergence.py --ppc 5 20 --cfl 0.05 --e 0.8
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from dsmcparcel.granular import GasSpec, haff_tau, haff_temperature, run_segments, write_gas_case  # noqa: E402
from dsmcparcel.series import read_collision_series  # noqa: E402

EDGES = [0, 0.5, 1, 1.5, 2, 3, 4, 5.5, 7.5, 10]


def one_run(work: Path, model: str, ppc: int, cfl: float, e: float, cells: int, seed: int) -> dict:
    spec = GasSpec(n_parcels=ppc * cells * cells, ny=cells, nz=cells, nu0=10.0, e=e, model=model,
                   seed=seed, delta_t=0.01, end_time=1.0)
    case = write_gas_case(work / f"{model}_ppc{ppc}_cfl{cfl}_e{e}", spec)
    wall = run_segments(case, spec, EDGES, cfl)
    s = read_collision_series(case, model)
    Th = haff_temperature(s["time"], spec)
    rel = s["T"] / Th - 1
    return {
        "model": model, "ppc": ppc, "nu_dt": cfl, "e": e, "parcels": spec.n_parcels,
        "steps": int(len(s["time"])), "t_end_over_tau": float(s["time"][-1] / haff_tau(spec)),
        "max_err": float(np.abs(rel).max()), "mean_err": float(np.abs(rel).mean()),
        "final_err": float(rel[-1]), "max_err_Txx": float(np.abs(s["Txx"] / Th - 1).max()),
        "wall_time": float(wall),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ppc", type=int, nargs="+", default=[5, 20, 100, 400])
    ap.add_argument("--cfl", type=float, nargs="+", default=[0.2, 0.1, 0.05],
                    help="nu dt values (collision probability per step)")
    ap.add_argument("--e", type=float, default=0.8)
    ap.add_argument("--cells", type=int, default=4, help="cells per side of the 2D box")
    ap.add_argument("--models", nargs="+", default=["modifiedNanbu", "noTimeCounter"])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--small", action="store_true", help="a quick sweep: ppc 5 20, nu dt 0.2 0.1, 2x2 cells")
    ap.add_argument("--out", type=Path, default=ROOT / "studies" / "results")
    ap.add_argument("--work", type=Path, default=None, help="folder for the cases (default: temporary)")
    args = ap.parse_args()
    if args.small:
        args.ppc, args.cfl, args.cells = [5, 20], [0.2, 0.1], 2

    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = args.work or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        for model in args.models:
            for ppc in args.ppc:
                for cfl in args.cfl:
                    row = one_run(work, model, ppc, cfl, args.e, args.cells, args.seed)
                    rows.append(row)
                    print(f"{model:14s} ppc={ppc:4d} nu*dt={cfl:5.3f} parcels={row['parcels']:6d} "
                          f"max_err={row['max_err']:.4f} mean_err={row['mean_err']:.4f} "
                          f"wall={row['wall_time']:.1f}s", flush=True)

    (args.out / "haff_convergence.json").write_text(json.dumps(rows, indent=2))
    lines = [f"# Haff's law error, e = {args.e}, up to t = 10 tau ({args.cells}x{args.cells} cells)", "",
             "| model | parcels/cell | nu dt | parcels | steps | max err | mean err | final err | max err Txx | wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['model']} | {r['ppc']} | {r['nu_dt']} | {r['parcels']} | {r['steps']} | "
                     f"{r['max_err']:.4f} | {r['mean_err']:.4f} | {r['final_err']:+.4f} | "
                     f"{r['max_err_Txx']:.4f} | {r['wall_time']:.1f} |")
    (args.out / "haff_convergence.md").write_text("\n".join(lines) + "\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    markers = {"modifiedNanbu": "o", "noTimeCounter": "s"}
    for model in args.models:
        for cfl in args.cfl:
            sel = [r for r in rows if r["model"] == model and r["nu_dt"] == cfl]
            if not sel:
                continue
            ax.loglog([r["wall_time"] for r in sel], [r["max_err"] for r in sel], marker=markers.get(model, "x"),
                      label=f"{model}, nu dt = {cfl}")
            for r in sel:
                ax.annotate(str(r["ppc"]), (r["wall_time"], r["max_err"]), fontsize=7,
                            textcoords="offset points", xytext=(3, 3))
    ax.axhline(0.02, color="k", lw=0.8, ls="--", label="2 %")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("max |T/T_Haff - 1| up to 10 tau")
    ax.set_title(f"Haff's law, e = {args.e} (labels: parcels per cell)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out / "haff_convergence.png", dpi=120)
    print(f"wrote {args.out}/haff_convergence.{{json,md,png}}")


if __name__ == "__main__":
    main()
