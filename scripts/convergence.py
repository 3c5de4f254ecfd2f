#!/usr/bin/env python3
"""Convergence of candela's integrators on one scene: RMSE against a reference versus render time.

Each integrator renders the scene at a rising sample budget (1, 2, 4, ... samples per pixel, or
passes for sppm); each render's RMSE against the reference and its time go into a CSV file and a
log-log plot (PNG and SVG, with matplotlib's Agg backend: no display). The time is the CPU time
of the whole render (all threads, preparation included: the photon maps, the form factors),
which other work on the machine changes far less than the wall clock; `--clock wall` plots
the wall clock (Image.prepare_time + Image.render_time) instead. Both are in the CSV. An unbiased
estimator's RMSE falls as time^(-1/2) (the dashed guide); a biased one (radiosity, photon
mapping) levels off at its bias.

Usage:
  PYTHONPATH=build/python scripts/convergence.py SCENE [-i path,photon,sppm]
      [--reference REF.exr | --reference-spp 4096] [--max-spp 256] [--resolution W,H]
      [--threads N] [--clock cpu|wall] [-o OUT]
      writes OUT.csv, OUT.png, OUT.svg (default: SCENE's stem)

Needs the module (build/python, docs/PYTHON.md), numpy and matplotlib (Debian python3-numpy,
python3-matplotlib). docs/PYTHON.md, "Convergence plots", has the plots of the example scenes.
"""
import argparse
import csv
import math
import pathlib
import sys
import time

import numpy as np

import candela


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scene", help="scene file (any format candela reads)")
    p.add_argument("-i", "--integrators", default="path,photon,sppm",
                   help="comma-separated integrators (default: path,photon,sppm)")
    p.add_argument("--reference", help="reference image (EXR/PFM/HDR of linear radiance)")
    p.add_argument("--reference-spp", type=int, default=4096,
                   help="without --reference: render one with path at this many spp")
    p.add_argument("--min-spp", type=int, default=1, help="the first budget (default 1)")
    p.add_argument("--max-spp", type=int, default=256, help="the last budget (default 256)")
    p.add_argument("--resolution", help="WIDTH,HEIGHT (overrides the camera's)")
    p.add_argument("--threads", type=int, default=0, help="worker threads (0 = all cores)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--clock", choices=["cpu", "wall"], default="cpu",
                   help="the time axis: CPU seconds of all threads (default) or wall seconds")
    p.add_argument("-o", "--output", help="output prefix (default: the scene's stem)")
    p.add_argument("--title", help="plot title (default: the scene file's name)")
    return p.parse_args(argv)


def budgets(lo, hi):
    if lo < 1 or hi < lo:
        raise SystemExit(f"convergence: expected 1 <= --min-spp <= --max-spp, found {lo}, {hi}")
    spp = lo
    while spp <= hi:
        yield spp
        spp *= 2


def rmse(image, reference):
    return float(np.sqrt(np.mean((image.astype(np.float64) - reference) ** 2)))


def plot(rows, reference_mean, title, prefix, clock):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.8), dpi=120)
    for name in dict.fromkeys(r["integrator"] for r in rows):
        mine = [r for r in rows if r["integrator"] == name]
        ax.loglog([r[clock] for r in mine], [r["rmse"] for r in mine], "o-", label=name)
    unbiased = [r for r in rows if r["integrator"] == "path"] or rows
    t0, e0 = unbiased[-1][clock], unbiased[-1]["rmse"]
    ts = np.geomspace(min(r[clock] for r in rows), max(r[clock] for r in rows), 20)
    ax.loglog(ts, e0 * np.sqrt(t0 / ts), "k--", lw=0.8, label=r"$\propto t^{-1/2}$")
    ax.set_xlabel("CPU time of the render (s), all threads, preparation included"
                  if clock == "cpu_seconds" else "wall time of the render (s): prepare + render")
    ax.set_ylabel("RMSE against the reference")
    ax.set_title(f"{title} (reference mean {reference_mean:.4g})")
    ax.grid(True, which="both", lw=0.3)
    ax.legend()
    fig.tight_layout()
    for ext in ["png", "svg"]:
        fig.savefig(f"{prefix}.{ext}")
    plt.close(fig)


def main(argv):
    args = parse_args(argv)
    scene = candela.load(args.scene)
    resolution = None
    if args.resolution:
        w, h = (int(v) for v in args.resolution.split(","))
        resolution = (w, h)
    candela.set_log_level("warning")
    if args.reference:
        reference = candela.read_image(args.reference).astype(np.float64)
    else:
        print(f"convergence: reference: path at {args.reference_spp} spp", file=sys.stderr)
        reference = np.asarray(scene.render(integrator="path", spp=args.reference_spp,
                                            seed=args.seed + 1000003, threads=args.threads,
                                            resolution=resolution), dtype=np.float64)
    rows = []
    for name in args.integrators.split(","):
        for spp in budgets(args.min_spp, args.max_spp):
            cpu = time.process_time()
            image = scene.render(integrator=name, spp=spp, seed=args.seed, threads=args.threads,
                                 resolution=resolution)
            cpu = time.process_time() - cpu
            array = np.asarray(image)
            if array.shape != reference.shape:
                raise SystemExit(f"convergence: the render is {array.shape[1]}x{array.shape[0]} "
                                 f"and the reference {reference.shape[1]}x{reference.shape[0]}")
            row = {"integrator": name, "spp": spp,
                   "seconds": image.prepare_time + image.render_time, "cpu_seconds": cpu,
                   "rmse": rmse(array, reference)}
            row["relative_rmse"] = row["rmse"] / max(float(reference.mean()), 1e-300)
            rows.append(row)
            print(f"{name:>10} {spp:6d} spp {row['seconds']:9.3f} s {cpu:9.3f} CPU s  "
                  f"RMSE {row['rmse']:.5g}",
                  file=sys.stderr)
    prefix = args.output or pathlib.Path(args.scene).stem
    with open(f"{prefix}.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["integrator", "spp", "seconds", "cpu_seconds",
                                               "rmse", "relative_rmse"])
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, float(reference.mean()), args.title or pathlib.Path(args.scene).name, prefix,
         "cpu_seconds" if args.clock == "cpu" else "seconds")
    print(f"convergence: wrote {prefix}.csv, {prefix}.png, {prefix}.svg")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except candela.SceneError as e:
        print(f"convergence: error: {e}", file=sys.stderr)
        sys.exit(1)
