#!/usr/bin/env python3
"""Prints the tables of docs/PERFORMANCE.md from candela_bench's JSON output.

usage: bench/summarize.py RESULTS.json

With --benchmark_repetitions=N each case ran N times; a table row is the repetition with the
least time (CPU time for the one-thread ray benchmarks, whose rays/s is per CPU second; wall time
for the renders), so that every counter in the row comes from the same run, and the row also
gives the median over the repetitions of its main figure. On a shared machine the least
disturbed run is the best estimate of what the code costs; the median shows the spread.
"""
import json
import statistics
import sys
from collections import defaultdict


def runs_by_name(benchmarks):
    runs = defaultdict(list)
    for b in benchmarks:
        if b.get("run_type") == "iteration" and "error_occurred" not in b:
            runs[b["run_name"]].append(b)
    return runs


def best(runs, key):
    return min(runs, key=lambda r: r[key])


def mega(x):
    return f"{x * 1e-6:.2f}"


def main():
    data = json.load(open(sys.argv[1]))
    ctx = data["context"]
    runs = runs_by_name(data["benchmarks"])
    reps = max(len(v) for v in runs.values())
    print(f"date {ctx['date']}, {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
          f"load average at start {', '.join(f'{x:.2f}' for x in ctx['load_avg'])}, "
          f"{reps} repetitions per case\n")

    print("Table 1. Embree closest hit, one thread (Mrays/s per CPU second; best, median)\n")
    print("| case | scene | rays | Mrays/s | median | hit % |")
    print("|---|---|---|---:|---:|---:|")
    what = {
        "BM_RawPrimarySingle": ("raw_intersect", "camera 1024x1024"),
        "BM_RawPrimary16": ("raw_intersect16", "camera 1024x1024"),
        "BM_RawRandomSingle": ("raw_intersect", "random 1M"),
        "BM_RawRandom16": ("raw_intersect16", "random 1M"),
        "BM_IntersectCoherentPrimary": ("intersect_coherent (+make_hit)", "camera 1024x1024"),
        "BM_IntersectRandom": ("intersect (+make_hit)", "random 1M"),
    }
    for name, rs in runs.items():
        family, scene = name.split("/")[:2]
        if family not in what:
            continue
        b = best(rs, "cpu_time")
        med = statistics.median(r["rays/s"] for r in rs)
        print(f"| {what[family][0]} | {scene} | {what[family][1]} | {mega(b['rays/s'])} | "
              f"{mega(med)} | {b['hit%']:.1f} |")

    print("\nTable 2. Whole `local` render 1024x1024, spp 1, against raw Embree packets on the "
          "same camera rays, same threads (best render of the repetitions; median ratio)\n")
    print("| scene | shadows | threads | render ms | rays/px | local Mrays/s | "
          "raw Mrays/s | local/raw | median local/raw | render() alone Mrays/s | "
          "render() alone/raw |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, rs in runs.items():
        if not name.startswith("BM_LocalRender/"):
            continue
        case, threads = name.split("/")[1:3]
        scene, _, shadows = case.partition("_")
        b = best(rs, "real_time")
        med = statistics.median(r["local/raw"] for r in rs)
        n = threads.split(":")[1]
        print(f"| {scene} | {'on' if shadows == 'shadows' else 'off'} | "
              f"{'all (' + str(ctx['num_cpus']) + ')' if n == '0' else n} | {b['real_time']:.1f} | "
              f"{b['rays/px']:.3f} | {mega(b['rays/s'])} | {mega(b['raw_rays/s'])} | "
              f"{100 * b['local/raw']:.1f} % | {100 * med:.1f} % | "
              f"{mega(b.get('loop_rays/s', float('nan')))} | "
              f"{100 * b.get('loop/raw', float('nan')):.1f} % |")

    print("\nTable 3. Where one thread's time goes in `local` (ns per pixel; best repetition)\n")
    cols = ["camera", "embree_raw16", "make_hit", "shade", "film_add", "render_no_alloc",
            "film_alloc", "render"]
    print("| scene | shadows | " + " | ".join(cols) + " | raw/render_no_alloc |")
    print("|---|---|" + "---:|" * (len(cols) + 1))
    for name, rs in runs.items():
        if not name.startswith("BM_LocalBreakdown/"):
            continue
        scene, _, shadows = name.split("/")[1].partition("_")
        b = best(rs, "real_time")
        vals = " | ".join(f"{b[c + '_ns/px']:.1f}" for c in cols)
        ratio = b["embree_raw16_ns/px"] / b["render_no_alloc_ns/px"]
        print(f"| {scene} | {'on' if shadows == 'shadows' else 'off'} | {vals} | "
              f"{100 * ratio:.1f} % |")


if __name__ == "__main__":
    main()
