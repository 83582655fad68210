#!/usr/bin/python3
"""Writes docs/bench/speed-vs-error.md and its PNG plots from one bench/run's results.

Inputs (all in RESULTS): the CSV tables of ts_bench_speed_error, peer.csv of griddata_peer.py,
targets.json of ts_bench_targets (Google Benchmark, aggregates), and run.csv (key,value pairs
bench/run records: date, commit, cpu pinned, data used). Nothing here measures anything: it only
reads, compares with the issue's targets and formats.
"""
import argparse
import csv
import json
import math
import os
import platform
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import scipy  # noqa: E402

# The general methods with the server's defaults, then the comparison variants (the previous
# defaults of idw and rbf, and delaunay filled by the nearest sensor outside the hull).
DEFAULT_GENERAL = ["idw", "rbf", "delaunay"]
VARIANTS = ["idw-classic", "rbf-cubic", "delaunay-nearest"]
GENERAL = DEFAULT_GENERAL + VARIANTS
# The trend method (the default) over pile, and over rbf for comparison.
TREND = ["trend", "trend-rbf"]
CPP_METHODS = ["pile"] + GENERAL + TREND
PEERS = ["griddata-linear", "griddata-nearest"]
# SciPy's thin-plate RBF on the same sensors: the reference of the trend method's target.
TPS = "rbf-tps"
TREND_TARGET = 0.8  # the default's mean FDS-lattice RMS, at most this times rbf-tps's
STYLE = {"pile": ("C0", "o"), "idw": ("C1", "s"), "idw-classic": ("C1", "D"), "rbf": ("C2", "^"),
         "rbf-cubic": ("C2", "v"), "delaunay": ("C5", "P"), "delaunay-nearest": ("C5", "X"),
         "griddata-linear": ("C3", "x"), "griddata-nearest": ("C4", "+"),
         "trend": ("C6", "*"), "trend-rbf": ("C6", "h"), "rbf-tps": ("C7", "1"),
         "fixed-step RMS": ("C0", "o"), "fixed-step max": ("C1", "s"), "trapezoid": ("C0", "o"),
         "seed-samples": ("C3", "s")}


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def fmt(v, digits=3):
    """A number in `digits` significant figures, '—' for NaN."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "—"
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 10 ** digits:
        return f"{v:,.0f}"
    if a < 1e-3:
        return f"{v:.{digits - 1}e}"
    return f"{v:.{max(0, digits - 1 - int(math.floor(math.log10(a))))}f}"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


class Results:
    def __init__(self, d):
        self.dir = d
        self.meta = {r["key"]: r["value"] for r in read_csv(os.path.join(d, "meta.csv"))}
        self.run = {r["key"]: r["value"] for r in read_csv(os.path.join(d, "run.csv"))}
        self.frames = read_csv(os.path.join(d, "interpolation.csv")) + read_csv(os.path.join(d, "peer.csv"))
        self.lopo = read_csv(os.path.join(d, "lopo.csv"))
        self.lopo_time = read_csv(os.path.join(d, "lopo_time.csv"))
        self.derived = read_csv(os.path.join(d, "derived.csv"))
        self.triangulation = read_csv(os.path.join(d, "triangulation.csv"))
        self.vis = read_csv(os.path.join(d, "visibility.csv"))
        self.vis_single = read_csv(os.path.join(d, "visibility_single.csv"))
        self.dose = read_csv(os.path.join(d, "route_dose.csv"))
        self.route = read_csv(os.path.join(d, "route_1km.csv"))
        self.encoding = read_csv(os.path.join(d, "encoding.csv"))
        self.gb = self._json("targets.json")
        self.gb_kept = self._json("targets_malloc_kept.json")

    def _json(self, name):
        path = os.path.join(self.dir, name)
        if not os.path.exists(path):
            return {"benchmarks": [], "context": {}}
        with open(path) as f:
            return json.load(f)

    def frame(self, dataset, case, method, grid, fields="1"):
        for r in self.frames:
            if (r["dataset"], r["case"], r["method"], r["grid_label"], r["fields"]) == (dataset, case, method, grid,
                                                                                       fields):
                return r
        return None

    def gb_median(self, name, kept=False):
        """(cpu, real, unit, label) of a Google Benchmark case's median aggregate."""
        for b in (self.gb_kept if kept else self.gb)["benchmarks"]:
            if b.get("run_name", b["name"]) == name and b.get("aggregate_name") == "median":
                return b["cpu_time"], b["real_time"], b["time_unit"], b.get("label", "")
        return None


def ms_of(value, unit):
    return value * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[unit]


# ---------------------------------------------------------------- plots

def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return name


def plot_curves(ax, curves, xlabel, ylabel, title):
    for name, pts in curves.items():
        pts = [(x, y) for x, y in pts if x > 0 and y > 0 and math.isfinite(x) and math.isfinite(y)]
        if not pts:
            continue
        color, marker = STYLE.get(name, ("k", "."))
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=color, label=name,
                linestyle="--" if name.startswith("griddata") else (":" if name in VARIANTS else "-"))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def plot_analytic(res, out_dir, grids):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, label in ((axes[0], "rms", "RMS error (K)"), (axes[1], "max", "max error (K)")):
        curves = {}
        for m in CPP_METHODS + PEERS + [TPS]:
            curves[m] = [(num(r["median_ms"]), num(r[key])) for g in grids
                         if (r := res.frame("analytic", "t300", m, g))]
        plot_curves(ax, curves, "time per temperature frame (ms, CPU)", label,
                    "analytic field (physics.md 4.7), 200 sensors; points: " + ", ".join(grids))
    return save(fig, out_dir, "interpolation-analytic.png")


def plot_fds(res, out_dir, grids, times):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    curves = {}
    for m in CPP_METHODS + PEERS + [TPS]:
        rms = [num(r["rms"]) for t in times if (r := fds_lattice_row(res, t, m))]
        mean_rms = float(np.mean(rms)) if rms else float("nan")
        curves[m] = [(num(r["median_ms"]), mean_rms) for g in grids if (r := res.frame("fds", "timing", m, g))]
    plot_curves(ax, curves, "time per temperature frame (ms, CPU)", "RMS error on the lattice (K)",
                "FDS model tunnel, 58 thermocouples; frames of " + ", ".join(grids))
    return save(fig, out_dir, "interpolation-fds.png")


def plot_lopo(res, out_dir, lopo):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    curves = {m: [(v["ms"], v["rms"])] for m, v in lopo.items()}
    plot_curves(ax, curves, "time for the whole sweep (ms, CPU)", "RMS error on held-out sensors (K)",
                "Memorial 615B leave-one-pile-out")
    return save(fig, out_dir, "interpolation-lopo.png")


def plot_visibility(res, out_dir):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    fixed = [r for r in res.vis if r["integrator"] == "fixed"]
    curves = {"fixed-step RMS": [(num(r["us_per_ray_median"]), num(r["rms_m"])) for r in fixed],
              "fixed-step max": [(num(r["us_per_ray_median"]), num(r["max_m"])) for r in fixed]}
    plot_curves(ax, curves, "time per ray (µs, CPU)", "distance error against exact (m)",
                "visibility, Memorial t = 1200 s; steps " + ", ".join(r["step_m"] for r in fixed) + " m")
    for r in fixed:
        ax.annotate(r["step_m"] + " m", (num(r["us_per_ray_median"]), num(r["rms_m"])), fontsize=7)
    exact = [r for r in res.vis if r["integrator"] == "exact"]
    if exact:
        ax.axvline(num(exact[0]["us_per_ray_median"]), color="k", linestyle=":", label="exact (error 0)")
        ax.legend(fontsize=8)
    return save(fig, out_dir, "visibility.png")


def plot_dose(res, out_dir):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    curves = defaultdict(list)
    for r in res.dose:
        if r["rule"] in ("trapezoid", "seed-samples"):
            curves[r["rule"]].append((num(r["ms_median"]), num(r["fed_rel_error"])))
    plot_curves(ax, dict(curves), "time per query (ms, CPU)", "relative FED error",
                "route dose against sub-step (4 to 0.25 s); reference: trapezoid at 0.05 s")
    for r in res.dose:
        if r["rule"] == "trapezoid":
            ax.annotate(r["max_step_s"] + " s", (num(r["ms_median"]), num(r["fed_rel_error"])), fontsize=7)
    return save(fig, out_dir, "route-dose.png")


# ---------------------------------------------------------------- sections

def fds_lattice_row(res, t, method):
    for r in res.frames:
        if r["dataset"] == "fds" and r["case"] == f"t{t}" and r["method"] == method and r["fields"] == "1":
            return r
    return None


def lopo_summary(res):
    """Per method: RMS and max over every held-out sensor, and the sweep's time."""
    acc = defaultdict(lambda: [0.0, 0, 0.0])
    for r in res.lopo:
        a = acc[r["method"]]
        a[0] += num(r["sum_sq"])
        a[1] += int(r["n"])
        a[2] = max(a[2], num(r["max_abs"]))
    out = {}
    for m, (ss, n, mx) in acc.items():
        t = next((num(r["ms_median"]) for r in res.lopo_time if r["method"] == m), float("nan"))
        out[m] = {"rms": math.sqrt(ss / n) if n else float("nan"), "max": mx, "n": n, "ms": t}
    peer = defaultdict(lambda: [0.0, 0, 0.0, 0.0, set()])
    for r in res.frames:
        if r["dataset"] != "lopo":
            continue
        p = peer[r["method"]]
        n = int(r["n_scored"])
        p[0] += num(r["rms"]) ** 2 * n
        p[1] += n
        p[2] = max(p[2], num(r["max"]))
        p[3] += num(r["median_ms"])
        p[4].add(r.get("dims", ""))
    for m, (ss, n, mx, ms, dims) in peer.items():
        out[m] = {"rms": math.sqrt(ss / n) if n else float("nan"), "max": mx, "n": n, "ms": ms,
                  "dims": ",".join(sorted(dims))}
    return out


def lopo_by_time(res):
    acc = defaultdict(lambda: [0.0, 0])
    for r in res.lopo:
        a = acc[(r["method"], str(int(num(r["time_s"]))))]
        a[0] += num(r["sum_sq"])
        a[1] += int(r["n"])
    for r in res.frames:
        if r["dataset"] == "lopo":
            a = acc[(r["method"], r["case"].split("-t")[-1])]
            a[0] += num(r["rms"]) ** 2 * int(r["n_scored"])
            a[1] += int(r["n_scored"])
    return {k: math.sqrt(v[0] / v[1]) if v[1] else float("nan") for k, v in acc.items()}


def dominance(res, grids, fds_times, lopo):
    """Every comparison of a general method with a griddata variant: (case, method, peer, faster, as_accurate)."""
    out = []
    for g in grids:
        for m in GENERAL:
            c = res.frame("analytic", "t300", m, g)
            for p in PEERS:
                q = res.frame("analytic", "t300", p, g)
                if c and q:
                    out.append((f"analytic {g}", m, p, num(c["median_ms"]), num(q["median_ms"]), num(c["rms"]),
                                num(q["rms"])))
    for t in fds_times:
        for m in GENERAL:
            c = fds_lattice_row(res, t, m)
            for p in PEERS:
                q = fds_lattice_row(res, t, p)
                if c and q:
                    out.append((f"FDS lattice t = {t} s", m, p, num(c["median_ms"]), num(q["median_ms"]),
                                num(c["rms"]), num(q["rms"])))
    for m in GENERAL:
        for p in PEERS:
            if m in lopo and p in lopo:
                out.append(("Memorial leave-one-pile-out", m, p, lopo[m]["ms"], lopo[p]["ms"], lopo[m]["rms"],
                            lopo[p]["rms"]))
    return out


def verdict(ok):
    return "**PASS**" if ok else "**FAIL**"


# ---------------------------------------------------------------- the report, section by section
# Each section takes the Report and returns its markdown chunks; main() joins them with "\n".

class Report:
    """What the sections share: the results, the output folder, and the cases found in the results."""

    def __init__(self, results_dir, out_dir):
        self.results_dir = results_dir
        self.out_dir = out_dir
        self.res = res = Results(results_dir)
        os.makedirs(out_dir, exist_ok=True)
        self.grids = [g for g in ("10k", "100k", "1M") if res.frame("analytic", "t300", "pile", g)]
        self.fds_times = [t for t in (30, 60, 120) if fds_lattice_row(res, t, "pile")]
        self.full = res.meta.get("fds_full_lattice") == "1"
        self.lopo = lopo_summary(res)
        self.dom = dominance(res, self.grids, self.fds_times, self.lopo)


def title(rep):
    """Reads nothing; prints the report's title and that bench/run writes it."""
    return ["# Speed against error\n",
            "Written by `bench/run` (issue 3); do not edit by hand: run `bench/run [DATA_DIR]` again.\n"]


def machine_and_method(rep):
    """Reads run.csv, meta.csv, targets.json's context, this Python; prints the machine table, how times are taken."""
    res, full = rep.res, rep.full
    md = []
    w = md.append
    w("## Machine and method\n")
    os_name = res.run.get("os", platform.platform())
    w(table(["", ""], [
        ["date (UTC)", res.run.get("date", "?")],
        ["commit", res.run.get("commit", "?")],
        ["CPU", res.run.get("cpu", "?")],
        ["cores seen / pinned to", f"{res.run.get('cores', '?')} / CPU {res.run.get('pinned_cpu', '?')}"],
        ["OS, kernel", f"{os_name}, {platform.release()}"],
        ["compiler", f"{res.meta.get('compiler', '?')}, {res.meta.get('build_type', '?')} (-O3), bench built in "
                     f"`{res.run.get('build_dir', '?')}`"],
        ["Google Benchmark", res.gb["context"].get("library_version", "1.7.1 (Debian)") +
         (", Debian's build (its 'Library was built as DEBUG' warning concerns the library's own "
          "checks, not the code timed)" if res.gb["context"].get("library_build_type") == "debug" else "")],
        ["Python, NumPy, SciPy", f"{platform.python_version()}, {np.__version__}, {scipy.__version__}"],
        ["Memorial data", res.meta.get("memorial", "?")],
        ["FDS data", ("full run, 750-point lattice per quantity: " if full else
                      "trimmed copy (no temperature lattice; 10 gas/smoke lattice points): ") +
         res.meta.get("fds_source", "?")],
        ["load during the run", res.run.get("loadavg", "?")],
    ]))
    w("\nEvery figure is one thread on one core (the process pinned with `taskset`). Times are the "
      "thread's **CPU time** (user + system, page faults included), the median of at least 5 repeats "
      "after a warm-up (3 for calls over a second) and of at least "
      f"{res.meta.get('budget_s', '?')} s of repeats: this machine's two cores are shared with other "
      "work, and the wall clock would also count the time others hold the core. Wall-clock medians are "
      "in the CSV files. The Google Benchmark target figures are medians of "
      f"{res.run.get('gb_repetitions', '?')} repetitions.\n")
    return md


def target_six_fields(rep):
    """Reads SixFields100k/0 (both JSON files) and the 100k six-field sweep; the frame target's row, or None."""
    res = rep.res
    six = res.gb_median("SixFields100k/0")
    six_kept = res.gb_median("SixFields100k/0", kept=True)
    six_table = res.frame("analytic", "t300", "pile", "100k", "6")
    if not six:
        return None
    cpu = ms_of(six[0], six[2])
    text = f"{fmt(cpu)} ms (Google Benchmark, CPU; wall {fmt(ms_of(six[1], six[2]))} ms)"
    if six_kept:
        text += f"; {fmt(ms_of(six_kept[0], six_kept[2]))} ms with glibc keeping freed memory"
    if six_table:
        text += f"; {fmt(num(six_table['median_ms']))} ms in the sweep below"
    return ["six fields, 100,000-point grid, 200 sensors, pile", "< 2 ms", text,
            verdict(cpu < 2) + ("" if cpu < 2 else f" ({fmt(cpu / 2, 2)}× the target)")]


def target_ray(rep):
    """Reads VisibilityRay200Cells and visibility_single.csv; the visibility-ray target's row, or None."""
    res = rep.res
    ray = res.gb_median("VisibilityRay200Cells")
    if not ray:
        return None
    us = ms_of(ray[0], ray[2]) * 1e3
    single = next((r for r in res.vis_single if r["what"] == "ray-200-cells" and r["integrator"] == "exact"), None)
    return ["visibility ray through 200 cells (exact)", "< 5 µs",
            f"{fmt(us)} µs ({ray[3]}; wall {fmt(ms_of(ray[1], ray[2]) * 1e3)} µs)" +
            (f"; {fmt(num(single['us_median']))} µs in the sweep" if single else ""),
            verdict(us < 5) + ("" if us < 5 else f" ({fmt(us / 5, 2)}× the target)")]


def target_route(rep):
    """Reads RouteDose1km/0 and /1 and route_1km.csv; the 1 km route-dose target's row, or None."""
    res = rep.res
    route = res.gb_median("RouteDose1km/0")  # every knot prepared afresh: a first query
    route_kept = res.gb_median("RouteDose1km/1")  # the knots a previous walk prepared, kept
    if not route:
        return None
    ms = ms_of(route[0], route[2])
    q = next((r for r in res.route if r["what"] == "query"), None)
    return ["1 km route dose at 1 s steps", "< 5 ms",
            f"{fmt(ms)} ms with every knot prepared afresh ({route[3]}; wall {fmt(ms_of(route[1], route[2]))} ms)" +
            (f"; {fmt(ms_of(route_kept[0], route_kept[2]))} ms with the knots kept from an earlier query"
             if route_kept else "") +
            (f"; {fmt(num(q['ms_median']))} ms in the sweep" if q else ""),
            verdict(ms < 5) + ("" if ms < 5 else f" ({fmt(ms / 5, 2)}× the target)")]


def target_trend(rep):
    """Reads trend's and rbf-tps's FDS lattice rows; the default method's target row, None unless both at every time."""
    res, fds_times = rep.res, rep.fds_times
    trend_rms = [num(fds_lattice_row(res, t, "trend")["rms"]) for t in fds_times if fds_lattice_row(res, t, "trend")]
    tps_rms = [num(fds_lattice_row(res, t, TPS)["rms"]) for t in fds_times if fds_lattice_row(res, t, TPS)]
    if not (trend_rms and len(trend_rms) == len(tps_rms) == len(fds_times)):
        return None
    mt, ms_ = sum(trend_rms) / len(trend_rms), sum(tps_rms) / len(tps_rms)
    return [f"default method (trend): mean RMS on the FDS lattice (t = {', '.join(map(str, fds_times))} s) "
            "against SciPy's thin-plate RBF on the same 58 thermocouples",
            f"≤ {TREND_TARGET} × rbf-tps",
            f"{fmt(mt)} K against {fmt(ms_)} K: {fmt(mt / ms_, 3)} × (per time: " +
            ", ".join(f"{fmt(a)} / {fmt(b)}" for a, b in zip(trend_rms, tps_rms)) + " K)",
            verdict(mt <= TREND_TARGET * ms_)]


def won(d):
    """Whether a dominance comparison is won: the method faster and at least as accurate."""
    return d[3] < d[4] and d[5] <= d[6]


def target_griddata(rep):
    """Reads the comparisons with griddata (analytic, FDS lattice, leave-one-pile-out); the griddata target's row."""
    lin = [d for d in rep.dom if d[1] in DEFAULT_GENERAL and d[2] == "griddata-linear"]
    lin_ok = [d for d in lin if won(d)]
    near = [d for d in rep.dom if d[1] in DEFAULT_GENERAL and d[2] == "griddata-nearest"]
    near_ok = [d for d in near if won(d)]
    per_method = "; ".join(
        f"{m} {sum(1 for d in lin_ok if d[1] == m)} of {sum(1 for d in lin if d[1] == m)}" for m in DEFAULT_GENERAL)
    return ["every general method (idw, rbf, delaunay) faster than griddata at equal or lower error",
            "faster and RMS ≤ on every case",
            f"against griddata linear: {len(lin_ok)} of {len(lin)} comparisons ({per_method}); against griddata "
            f"nearest: {len(near_ok)} of {len(near)} (details below)",
            verdict(len(lin_ok) == len(lin) and len(lin) > 0)]


def targets(rep):
    """Reads targets.json, targets_malloc_kept.json, the sweeps; prints the targets, their verdicts, the malloc note."""
    res = rep.res
    md = []
    w = md.append
    w("## Targets (issue 3)\n")
    rows = [r for r in (target_six_fields(rep), target_ray(rep), target_route(rep), target_trend(rep)) if r]
    rows.append(target_griddata(rep))
    w(table(["target", "wanted", "measured", "verdict"], rows))
    six = res.gb_median("SixFields100k/0")
    six_kept = res.gb_median("SixFields100k/0", kept=True)
    if six and six_kept:
        fresh, kept = ms_of(six[0], six[2]), ms_of(six_kept[0], six_kept[2])
        w(f"\nThe six-field frame costs {fmt(fresh)} ms in a fresh process and {fmt(kept)} ms when glibc keeps "
          "the memory it frees (`GLIBC_TUNABLES=glibc.malloc.mmap_threshold=…:trim_threshold=…`). The target "
          "case runs a frame loop as the server does, `FieldModel::OnGridInto` reusing one set of frame "
          "buffers, so the two agree; the sweep below calls `FieldModel::OnGrid`, which allocates a frame's "
          "buffers each time and pays the page faults of fresh memory. The verdict uses the first figure.\n")
    return md


def griddata_comparisons(rep):
    """Reads the comparisons with griddata; prints every one with griddata linear and every one the defaults lost."""
    lin = [d for d in rep.dom if d[1] in DEFAULT_GENERAL and d[2] == "griddata-linear"]
    md = []
    w = md.append
    w("\nThe griddata comparison counts a case as won only when the method is both faster and at least "
      "as accurate (RMS) as griddata on the same sensors and points; the verdict is against griddata's "
      "default, linear (with its NaN outside the convex hull filled by nearest, as an engineer must), for "
      "the three general methods with the defaults the server uses (one set for every case). Every "
      "comparison with griddata linear:\n")
    w(table(["case", "method", "method ms", "griddata ms", "method RMS K", "griddata RMS K", "won"],
            [[c, m, fmt(tm), fmt(tp), fmt(em), fmt(ep), "yes" if (tm < tp and em <= ep) else
              "**no** (" + " and ".join(x for x, bad in (("time", tm >= tp), ("error", em > ep)) if bad) + ")"]
             for c, m, p, tm, tp, em, ep in lin]))
    lost = [d for d in rep.dom if d[1] in DEFAULT_GENERAL and not won(d)]
    w("\nLost comparisons of the defaults against either griddata variant:\n")
    if lost:
        w(table(["case", "method", "against", "method ms", "griddata ms", "method RMS", "griddata RMS", "lost on"],
                [[c, m, p, fmt(tm), fmt(tp), fmt(em), fmt(ep),
                  " and ".join(x for x, bad in (("time", tm >= tp), ("error", em > ep)) if bad)]
                 for c, m, p, tm, tp, em, ep in lost]))
    else:
        w("none.\n")
    return md


def six_field_frames(rep):
    """Reads SixFields100k/0-4 in targets.json; prints the first target's frame time with each method, if any."""
    frames = [(m, rep.res.gb_median(f"SixFields100k/{i}"))
              for i, m in enumerate(["pile"] + DEFAULT_GENERAL + ["trend"])]
    frames = [(m, f) for m, f in frames if f]
    if not frames:
        return []
    return ["\nThe six-field frame of the first target with each method (Google Benchmark, `OnGridInto`, "
            "100,000 points, 200 sensors): " + ", ".join(f"{m} {fmt(ms_of(f[0], f[2]))} ms" for m, f in frames) +
            ".\n"]


def interpolation_intro(rep):
    """Reads nothing; prints section 1's heading and what the methods are."""
    return ["\n## 1. Interpolation\n",
            "Methods, with the defaults the server uses (docs/science.md): `pile` (the seed's); `idw` (the 16 "
            "nearest sensors, eight upstream and eight downstream, power 1, each sensor's value carried along its "
            "vertical gradient, within the range of the values used); `rbf` (polyharmonic r with a linear term); "
            "`delaunay` (linear on CGAL's Delaunay tetrahedralisation, the nearest hull point's value outside the "
            "hull). The three general methods measure distance with an across-tunnel metre counted as 0.3 m (rbf "
            "also an along-tunnel one). Variants for comparison: `idw-classic` and `rbf-cubic` are the previous "
            "defaults (Shepard's global power-2 mean; r³; both Euclidean), `delaunay-nearest` fills outside the "
            "hull with the nearest sensor (in the same metric), as griddata's users do. Times per frame through "
            "`FieldModel::OnGrid`: the live samples at t, the interpolation, and, for six fields, temperature, "
            "optical density, O2, CO, CO2 and visibility. delaunay's triangulation is built once per set of live "
            "sensors and kept by the model, so the timed frames reuse it as a server's frames do; its cost alone "
            "is in the triangulation table. griddata gets the samples ready-made, triangulates on every call and "
            "computes one field. `trend` is the server's default: pile with a flame zone over the fire built from "
            "the experiment's metadata (fire, heat release, ventilation) and capped by the thermocouples in it, "
            "pile alone where the metadata lacks them (docs/science.md); `trend-rbf` is the same over rbf. "
            "`rbf-tps` is SciPy's `RBFInterpolator(kernel=\"thin_plate_spline\")` on the same sensors and "
            "coordinates, fitted and evaluated per call, timed like griddata.\n"]


def analytic(rep):
    """Reads the analytic rows of interpolation.csv, peer.csv, and triangulation.csv; prints 1 (a), writes its plot."""
    res, grids = rep.res, rep.grids
    md = []
    w = md.append
    w("### (a) Analytic field, physics.md §4.7\n")
    w("The Memorial tunnel's box (853.4 × 8.8 × 7.9 m), fire at x = 616.65 m, 2.2 m/s, a 100 MW design "
      "fire (n = 3, 100 GJ) at t = 300 s; 200 thermocouples at 20 stations (the Memorial loops and five more), "
      "each a centreline pile of 8 heights plus two sensors 3 m off-centre at 6.5 m; 1.5 K Gaussian noise. "
      "Truth: the field itself at every grid point, the whole box (portals and corners included).\n")
    rows = []
    for g in grids:
        for m in CPP_METHODS + PEERS + [TPS]:
            r = res.frame("analytic", "t300", m, g)
            r6 = res.frame("analytic", "t300", m, g, "6")
            if not r:
                continue
            rows.append([m, g, r["cells"], fmt(num(r["median_ms"])), fmt(num(r6["median_ms"])) if r6 else "—",
                         fmt(num(r["rms"])), fmt(num(r["max"]))])
    w(table(["method", "grid", "points", "temperature ms", "six fields ms", "RMS K", "max K"], rows))
    cover = [r for r in res.frames if r["dataset"] == "analytic" and r["method"] == "griddata-linear"]
    if cover:
        w(f"\ngriddata linear covers {fmt(100 * num(cover[0]['hull_coverage']), 2)} % of the points with its "
          "hull (the rest filled by nearest).\n")
    worst = [(m, r["worst_at"]) for m in ("pile", "rbf", "delaunay")
             if (r := res.frame("analytic", "t300", m, grids[-1])) and r.get("worst_at")]
    if worst:
        w(f"\nWorst points on the {grids[-1]} grid: " + "; ".join(f"{m} {at} °C" for m, at in worst) + ".\n")
    w("\n![analytic](" + plot_analytic(res, rep.out_dir, grids) + ")\n")
    if res.triangulation:
        w("\nWhat delaunay's first frame adds (a triangulation built anew; later frames reuse it while the "
          "live sensors stay the same):\n")
        w(table(["data", "sensors", "dimension of their hull", "ms"],
                [[r["dataset"], r["sensors"], r["dimension"], fmt(num(r["ms_median"]))] for r in res.triangulation]))
    return md


def fds_lattice(rep):
    """Reads the FDS rows and meta.csv's lattice flag; prints 1 (b)'s lattice table and plot, or why there are none."""
    res, grids, fds_times = rep.res, rep.grids, rep.fds_times
    md = []
    w = md.append
    w("\n### (b) FDS model tunnel: sensors = the 58 thermocouples, truth = the lattice\n")
    if not rep.full:
        w("Only the trimmed copy was available: it has no temperature lattice, so the temperature cannot "
          "be scored here; the derived fields below are scored at its 10 gas and smoke lattice points "
          "(XO2, XCO, XCO2, K). Give the full run's folder to `bench/run` for the 750-point lattice.\n")
        return md
    w("The full run (`model_tunnel_devc.csv.gz`): truth is the 750-point TEMPERATURE lattice "
      "(50 × 3 × 5, x 0.1–9.9 m) at each time; the frames are timed on the tunnel box.\n")
    rows = []
    for m in CPP_METHODS + PEERS + [TPS]:
        cells = []
        for t in fds_times:
            r = fds_lattice_row(res, t, m)
            cells += [fmt(num(r["rms"])), fmt(num(r["max"]))] if r else ["—", "—"]
        r100 = res.frame("fds", "timing", m, "100k")
        r100_6 = res.frame("fds", "timing", m, "100k", "6")
        lat = fds_lattice_row(res, fds_times[0], m) if fds_times else None
        rows.append([m] + cells + [fmt(num(lat["median_ms"])) if lat else "—",
                                   fmt(num(r100["median_ms"])) if r100 else "—",
                                   fmt(num(r100_6["median_ms"])) if r100_6 else "—"])
    head = ["method"] + [f"{k} t = {t} s" for t in fds_times for k in ("RMS K", "max K")]
    w(table(head + ["750 points ms", "100k frame ms", "100k six fields ms"], rows))
    worst = [(m, r["worst_at"]) for m in CPP_METHODS
             if (r := fds_lattice_row(res, fds_times[-1], m)) and r.get("worst_at")]
    if worst:
        w(f"\nWhere the largest error sits at t = {fds_times[-1]} s: " +
          "; ".join(f"{m} {at} °C" for m, at in worst) +
          " (the hottest lattice points lie in the flame above the burner at x ≈ 3 m, where no thermocouple "
          "is).\n")
    w("\n![fds](" + plot_fds(res, rep.out_dir, grids, fds_times) + ")\n")
    return md


def derived_fields(rep):
    """Reads derived.csv; prints the derived fields' errors against FDS's own at the last time, if any."""
    res = rep.res
    if not res.derived:
        return []
    md = []
    w = md.append
    t_last = max(num(r["time_s"]) for r in res.derived)
    w(f"\nDerived fields against FDS's own, t = {fmt(t_last)} s (the derivation's default constants of "
      "docs/science.md, not this fire's: EPUMO2 17.5 MJ/kg, soot yield 0.10, CO yield 0.05): this "
      "measures the derivation model more than the interpolation.\n")
    rows = []
    for field in ("o2", "co", "co2", "extinction"):
        line = [field]
        for m in CPP_METHODS:
            r = next((r for r in res.derived if r["field"] == field and r["method"] == m and
                      num(r["time_s"]) == t_last), None)
            line.append(f"{fmt(num(r['rms']))} / {fmt(num(r['max']))}" if r else "—")
        r = next((r for r in res.derived if r["field"] == field and num(r["time_s"]) == t_last), None)
        line.append(fmt(num(r["truth_mean"])) if r else "—")
        line.append(r["n"] if r else "—")
        rows.append(line)
    w(table(["field"] + [f"{m} RMS / max" for m in CPP_METHODS] + ["FDS mean", "points"], rows))
    return md


def leave_one_pile_out(rep):
    """Reads lopo.csv, lopo_time.csv and the lopo rows of peer.csv; prints 1 (c), writing its plot."""
    res, lopo = rep.res, rep.lopo
    md = []
    w = md.append
    w("\n### (c) Leave-one-pile-out, Memorial 615B\n")
    dims = lopo.get("griddata-linear", {}).get("dims", "xyz")
    n_piles = len({r["pile_x_m"] for r in res.lopo})
    w(f"Each of the {n_piles} thermocouple piles removed in turn and its sensors predicted from the others "
      "(t = 300, 600, 900, 1200 s; the end piles are extrapolation). Time: the whole sweep of every case." +
      ("" if dims == "xyz" else f" The sensors span no extent along the axes missing from '{dims}' (all on "
       f"the centreline), so griddata works in {len(dims)}-D ({', '.join(dims)}).") + "\n")
    rows = []
    by_time = lopo_by_time(res)
    times = sorted({k[1] for k in by_time}, key=float)
    for m in CPP_METHODS + PEERS + [TPS]:
        if m not in lopo:
            continue
        v = lopo[m]
        rows.append([m, fmt(v["rms"]), fmt(v["max"])] + [fmt(by_time.get((m, t), float("nan"))) for t in times] +
                    [v["n"], fmt(v["ms"])])
    w(table(["method", "RMS K", "max K"] + [f"RMS t = {t} s" for t in times] + ["sensors scored", "sweep ms"],
            rows))
    w("\n![lopo](" + plot_lopo(res, rep.out_dir, lopo) + ")\n")
    w("\nThe leave-one-pile-out error is dominated by the three piles beside the fire (x = 603.6, 615.2 and "
      "627.2 m), which no method can predict from piles 12 to 30 m away; differences of a few kelvin in the "
      "overall RMS there decide the comparison. The sweep calls `InterpolateAt` without a cache: every case "
      "pays its own triangulation.\n")
    return md


def memorial_frames(rep):
    """Reads the memorial rows of interpolation.csv; prints the Memorial frame times, if any."""
    res = rep.res
    if not [r for r in res.frames if r["dataset"] == "memorial"]:
        return []
    md = []
    w = md.append
    w("\nMemorial frames (t = 1200 s, 100k points), timed only: its 18 CO analysers add the measured CO field "
      "(the calibrated trend on the local temperature, and the residuals within their radius of an analyser, "
      "docs/science.md \"Measured quantities\") to the six-field frame.\n")
    rows = []
    for m in CPP_METHODS:
        r1 = res.frame("memorial", "t1200", m, "100k")
        r6 = res.frame("memorial", "t1200", m, "100k", "6")
        if r1 and r6:
            rows.append([m, fmt(num(r1["median_ms"])), fmt(num(r6["median_ms"]))])
    w(table(["method", "temperature ms", "six fields ms"], rows))
    return md


def visibility(rep):
    """Reads visibility.csv, visibility_single.csv; prints section 2 (integrators, defect, one ray), writes its plot."""
    res = rep.res
    md = []
    w = md.append
    w("\n## 2. Visibility\n")
    w("Memorial 615B at t = 1200 s (forward fans, smoke south of the fire): the extinction coefficient "
      "through `FieldModel::OnGrid` (pile) on x 560 m to the south portal at QueryVisibility's spacing "
      "min(width, height)/32 = 0.247 m; 144 sight lines from 6 positions × 3 heights in 8 directions, "
      "C = 3, cap 30 m. Error: |distance − exact distance|.\n")
    rows = [[r["integrator"], r["step_m"] if r["integrator"] == "fixed" else "—", fmt(num(r["us_per_ray_median"])),
             fmt(num(r["rms_m"])), fmt(num(r["max_m"])), r["reasons"],
             (f"{r['worst_ray']}: {fmt(num(r['worst_fixed_m']), 5)} m against {fmt(num(r['worst_exact_m']), 5)} m"
              if r.get("worst_ray") else "—")] for r in res.vis]
    w(table(["integrator", "step m", "µs per ray", "RMS error m", "max error m", "ends", "worst ray"], rows))
    bad = [r for r in res.vis if r.get("worst_on_step_boundary") == "1"]
    if bad:
        w("\n**Defect seen:** with steps of " + ", ".join(r["step_m"] + " m" for r in bad) +
          ", the worst ray's sight ends exactly on a step boundary, far from the exact crossing: the "
          "fixed-step integrator's linear crossing within the step was not found, so that error is not the "
          "step length's. (Seen on a ray across the tunnel, where the field is uniform in y: the crossing "
          "formula (−k0 + √(k0² + 4a·need)) / 2a cancels catastrophically when a = (k1 − k0) / 2h is tiny "
          "but not zero; 2·need / (k0 + √(k0² + 4a·need)) is the stable form.)\n")
    w("\n")
    rows = [[r["what"], r["integrator"] + (f" {r['step_m']} m" if r["integrator"] == "fixed" else ""),
             r["cells"] if r["cells"] != "0" else "—", fmt(num(r["us_median"]))] for r in res.vis_single]
    w(table(["what", "integrator", "cells", "µs"], rows))
    w("\n`ray-200-cells`: one oblique ray that never reaches the threshold, through that many cells; "
      "`query-*`: the whole `QueryVisibility`, computing the extinction on the box around the ray first.\n")
    w("\n![visibility](" + plot_visibility(res, rep.out_dir) + ")\n")
    return md


def route_dose(rep):
    """Reads route_dose.csv, route_1km.csv; prints section 3 (reference, rules' errors, 1 km route), writes its plot."""
    res = rep.res
    md = []
    w = md.append
    w("\n## 3. Route dose\n")
    ref = next((r for r in res.dose if r["rule"].startswith("reference")), None)
    if ref:
        w("Memorial 615B, pile: from x = 560 m to the north portal at 1 m/s leaving at 1800 s (the reversed "
          f"fans drive the smoke north), head height. Reference: trapezoid at 0.05 s ({ref['steps']} steps), "
          f"FED {fmt(num(ref['fed']), 5)}, FED 0.3 at {fmt(num(ref['t03_s']), 6)} s, 1.0 at "
          f"{fmt(num(ref['t1_s']), 6)} s. Sub-steps set by time alone.\n")
    rows = [[r["rule"], r["max_step_s"], r["steps"], fmt(num(r["ms_median"])), fmt(num(r["fed"]), 6),
             fmt(num(r["fed_rel_error"])), fmt(num(r["t03_error_s"])), fmt(num(r["t1_error_s"]))]
            for r in res.dose if not r["rule"].startswith("reference")]
    w(table(["rule", "sub-step s", "steps", "ms per query", "FED", "relative error", "t(0.3) error s",
             "t(1.0) error s"], rows))
    w("\n![route dose](" + plot_dose(res, rep.out_dir) + ")\n")
    w("\nThe 1 km route of the target (x 100 → 850 → 600 m at 1 m/s from t = 300 s, 1 s sub-steps) and "
      "where its time goes:\n")
    w(table(["part", "steps", "ms"], [[r["what"], r["steps"], fmt(num(r["ms_median"]))] for r in res.route]))
    return md


def encoding(rep):
    """Reads encoding.csv; prints section 4 (bytes and worst errors per field and encoding, encode/decode time)."""
    res = rep.res
    md = []
    w = md.append
    w("\n## 4. Frame encoding\n")
    w("A Memorial frame (t = 1200 s, pile, 100,000 points); quantized bytes include the 8-byte header "
      "(offset, scale as float32). The bound is what the encoder states (scale/2 plus the float rounding "
      "of the decoded value).\n")
    rows = []
    fields = []
    for r in res.encoding:
        if r["field"] not in fields:
            fields.append(r["field"])
    for f in fields:
        line = [f]
        mn = mx = None
        for enc in ("float32", "uint16", "uint8"):
            r = next((r for r in res.encoding if r["field"] == f and r["encoding"] == enc), None)
            if not r:
                line += ["—", "—"]
                continue
            mn, mx = num(r["min"]), num(r["max"])
            line.append(f"{int(r['bytes']):,}")
            if enc != "float32":
                line.append(f"{fmt(num(r['worst_error']))} (bound {fmt(num(r['stated_bound']))})")
        rows.append([line[0], f"{fmt(mn)} – {fmt(mx)}"] + line[1:])
    w(table(["field", "range", "float32 bytes", "16-bit bytes", "16-bit worst error", "8-bit bytes",
             "8-bit worst error"], rows))
    enc16 = [r for r in res.encoding if r["encoding"] == "uint16"]
    if enc16:
        w(f"\nEncoding 100,000 values takes {fmt(num(enc16[0]['encode_ms']))} ms and decoding "
          f"{fmt(num(enc16[0]['decode_ms']))} ms (16-bit, temperature).\n")
    return md


def measured_gases(rep):
    """Reads the gas_*.csv tables through bench/report_gas.py; prints section 5 (measured gases), writes its plot."""
    return [__import__("report_gas").section(rep.results_dir, rep.out_dir)]


def write_report(rep, md):
    """Reads the sections' chunks; writes them, joined by newlines, to OUT_DIR/speed-vs-error.md, says so on stderr."""
    with open(os.path.join(rep.out_dir, "speed-vs-error.md"), "w") as f:
        f.write("\n".join(md))
    print(f"report: wrote {os.path.join(rep.out_dir, 'speed-vs-error.md')}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", help="the folder with the benchmark tables")
    ap.add_argument("out_dir", help="where speed-vs-error.md and the plots go (docs/bench)")
    args = ap.parse_args()
    rep = Report(args.results, args.out_dir)
    md = []
    for section in (title, machine_and_method, targets, griddata_comparisons, six_field_frames,
                    interpolation_intro, analytic, fds_lattice, derived_fields, leave_one_pile_out,
                    memorial_frames, visibility, route_dose, encoding, measured_gases):
        md += section(rep)
    write_report(rep, md)


if __name__ == "__main__":
    main()
