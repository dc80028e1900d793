"""Run glemu's benchmarks side by side with PyOpenGL + Mesa and plain moderngl.

    python -m benchmarks.run                 # every workload, full sizes (a few minutes)
    python -m benchmarks.run --quick         # a few frames each (CI)
    python -m benchmarks.run immediate soak  # some workloads
    python -m benchmarks.run --json out.json

Prints one row per workload and implementation - median time per frame, glemu's rate against
Mesa's and against plain moderngl's, glemu's shader compilations and buffer / uniform / texture
uploads per frame, peak Python heap (tracemalloc) during a frame and the process RSS - then the
targets, met or missed.  The same figures go to a JSON file (default benchmarks/results.json).
Only ratios taken in the same run mean anything: absolute times depend on the machine.
"""
from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

from benchmarks import harness
from benchmarks.workloads import Params, by_name

_MiB = 1024 * 1024


def _ms(s) -> str:
    return "-" if s is None else f"{s * 1e3:9.2f}"


def _ratio(a, b) -> float | None:
    """Rate of the implementation with time ``a`` relative to the one with time ``b``."""
    if a is None or b is None or a == 0:
        return None
    return b / a


def add_ratios(res: dict) -> None:
    impls = res["impls"]
    g = impls.get("glemu", {}).get("median_s")
    res["glemu_vs_mesa"] = _ratio(g, impls.get("mesa", {}).get("median_s"))
    res["glemu_vs_plain"] = _ratio(g, impls.get("plain", {}).get("median_s"))
    ref = impls.get("ref", {}).get("median_s")
    if g is not None and ref:  # Phong workloads: their time over the Gouraud scene's
        res["phong_vs_gouraud"] = g / ref


def targets(results: dict[str, dict]) -> list[dict]:
    """The targets of issue 5, each evaluated on this run's figures."""
    out = []

    def add(workload, text, value, ok, unit=""):
        out.append({"workload": workload, "target": text, "value": value, "met": ok,
                    "unit": unit})

    def glemu(name):
        return results.get(name, {}).get("impls", {}).get("glemu")

    r = results.get("immediate")
    if r and r.get("glemu_vs_mesa") is not None:
        v = r["glemu_vs_mesa"]
        add("immediate", "vertex rate >= 5x PyOpenGL+Mesa", v, v >= 5.0, "x")
    for name in ("display_list", "vertex_arrays"):
        r = results.get(name)
        if not r:
            continue
        if r.get("glemu_vs_mesa") is not None:
            v = r["glemu_vs_mesa"]
            add(name, "rate >= Mesa's", v, v >= 1.0, "x")
        if r.get("glemu_vs_plain") is not None:
            v = r["glemu_vs_plain"]
            add(name, "rate >= 90% of plain moderngl", v, v >= 0.9, "x")
    r = results.get("state_churn")
    if r and glemu("state_churn"):
        if r.get("glemu_vs_mesa") is not None:
            v = r["glemu_vs_mesa"]
            add("state_churn", "frame rate >= Mesa's", v, v >= 1.0, "x")
        pf = glemu("state_churn")["per_frame"]
        add("state_churn", "no compilation after the first frame", pf["compilations"],
            pf["compilations"] == 0)
        spheres = r.get("spheres", 24)
        add("state_churn", f"uniform uploads/frame <= 2 per sphere ({2 * spheres})",
            pf["uniform_uploads"], pf["uniform_uploads"] <= 2 * spheres)
    for name, text, limit in (("fill_phong", "Phong fill time <= 2x Gouraud", 2.0),
                              ("lights8_phong", "(no target) Phong time / Gouraud, 8 lights",
                               None)):
        r = results.get(name)
        if r and r.get("phong_vs_gouraud") is not None:
            v = r["phong_vs_gouraud"]
            add(name, text, v, None if limit is None else v <= limit, "x")
    s = glemu("soak")
    if s:
        add("soak", "Python heap growth after the check frame (tracemalloc)",
            s["heap_growth_bytes"], s["heap_growth_bytes"] <= 64 * 1024, "B")
        add("soak", "RSS growth after the check frame", s["rss_growth_bytes"],
            s["rss_growth_bytes"] <= 2 * _MiB, "B")
        add("soak", "GPU objects at the end == at the check frame",
            s["gpu_objects_end"] == s["gpu_objects_at_check"],
            s["gpu_objects_end"] == s["gpu_objects_at_check"])
    for name in ("per_draw", "per_draw_matrix", "per_draw_lists"):
        d = glemu(name)
        if d:
            v = d["python_per_draw_s"] * 1e6
            add(name, "Python time per draw <= 20 us", v, v <= 20.0, "us")
    return out


def print_table(results: list[dict], file=None) -> None:
    file = file or sys.stdout
    hdr = (f"{'workload':16s} {'impl':6s} {'ms/frame':>9s} {'issue ms':>9s} {'x Mesa':>7s} "
           f"{'% plain':>7s} {'comp':>5s} {'buf up':>6s} {'unif up':>7s} {'tex up':>6s} "
           f"{'draws':>6s} {'py peak':>8s} {'RSS':>7s}")
    print(hdr, file=file)
    print("-" * len(hdr), file=file)
    for res in results:
        first = True
        for name in ("glemu", "mesa", "plain", "ref"):
            e = res["impls"].get(name)
            label = res["name"] if first else ""
            if e is None:
                why = res["skipped"].get(name)
                if why:
                    print(f"{label:16s} {name:6s} skipped: {why}", file=file)
                    first = False
                continue
            first = False
            pf = e.get("per_frame") or {}
            vs_mesa = vs_plain = ""
            if name == "glemu":
                if res.get("glemu_vs_mesa") is not None:
                    vs_mesa = f"{res['glemu_vs_mesa']:6.2f}x"
                if res.get("glemu_vs_plain") is not None:
                    vs_plain = f"{100 * res['glemu_vs_plain']:6.1f}%"

            def c(k, pf=pf):
                return f"{pf[k]:.1f}" if k in pf else "-"
            peak = e.get("tracemalloc_peak_bytes")
            rss = e.get("rss_bytes", e.get("rss_end_bytes"))
            print(f"{label:16s} {name:6s} {_ms(e['median_s'])} {_ms(e.get('median_issue_s'))} "
                  f"{vs_mesa:>7s} {vs_plain:>7s} {c('compilations'):>5s} "
                  f"{c('buffer_uploads'):>6s} {c('uniform_uploads'):>7s} "
                  f"{c('texture_uploads'):>6s} {c('draw_calls'):>6s} "
                  f"{(f'{peak / _MiB:7.1f}M' if peak is not None else '-'):>8s} "
                  f"{(f'{rss / _MiB:6.0f}M' if rss else '-'):>7s}", file=file)
        if res.get("note"):
            print(f"{'':16s} note: {res['note']}", file=file)


def print_targets(tlist: list[dict], file=None) -> None:
    file = file or sys.stdout
    print("\ntargets (ratios from this run):", file=file)
    for t in tlist:
        mark = {True: "MET   ", False: "MISSED", None: "info  "}[t["met"]]
        v = t["value"]
        if isinstance(v, float):
            v = f"{v:.3g}{t['unit']}"
        elif t["unit"] == "B" and isinstance(v, int):
            v = f"{v} B"
        print(f"  {mark} {t['workload']:14s} {t['target']}: {v}", file=file)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.run", description=__doc__.split(
        "\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workloads", nargs="*", help="names (default: all)")
    ap.add_argument("--quick", action="store_true", help="a few frames per workload (CI)")
    ap.add_argument("--scale", type=float, default=1.0,
                    help="multiply vertex and draw counts (tests use small ones)")
    ap.add_argument("--size", type=int, default=None, help="frame edge for every workload")
    ap.add_argument("--soak-frames", type=int, default=None,
                    help="soak length (default 10000, 300 with --quick)")
    ap.add_argument("--json", default=str(Path(__file__).resolve().parent / "results.json"),
                    help="where to write the figures (default benchmarks/results.json)")
    args = ap.parse_args(argv)
    cfg = harness.QUICK if args.quick else harness.FULL
    soak = args.soak_frames or (300 if args.quick else 10_000)
    p = Params(scale=args.scale, size=args.size, soak_frames=soak,
               soak_check_at=min(100, max(1, soak // 3)))
    t0 = time.perf_counter()
    results = []
    for w in by_name(args.workloads):
        print(f"... {w.name}", file=sys.stderr, flush=True)
        res = harness.run_workload(w, p, cfg)
        add_ratios(res)
        results.append(res)
    tlist = targets({r["name"]: r for r in results})
    print_table(results)
    print_targets(tlist)
    import glemu.backends

    info = glemu.backends.describe()
    doc = {
        "machine": {"python": platform.python_version(), "platform": platform.platform(),
                    "cpus": __import__("os").cpu_count(), "renderer": info.get("renderer"),
                    "peak_rss_bytes": harness.peak_rss_bytes()},
        "params": {"quick": args.quick, "scale": args.scale, "size": args.size,
                   "soak_frames": soak, "rounds": cfg.rounds, "max_frames": cfg.max_frames},
        "seconds": time.perf_counter() - t0,
        "workloads": results,
        "targets": tlist,
    }
    Path(args.json).write_text(json.dumps(doc, indent=1, default=str))
    print(f"\n{len(results)} workloads in {doc['seconds']:.0f} s; figures in {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
