#!/usr/bin/python3
"""The measured-gas section of docs/bench/speed-vs-error.md (issue 14, item 3), from the gas_*.csv
tables of `ts_bench_speed_error --only gases`. bench/report.py calls section(); run alone,
`report_gas.py RESULTS OUT_DIR` writes the plot into OUT_DIR and prints the section. It measures
nothing: every number is read from the tables.
"""
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report import fmt, num, read_csv, save, table  # noqa: E402

METHODS = ["blend", "calibrated", "idw-only", "trend-only"]
STYLE = {"blend": ("C3", "x"), "calibrated": ("C0", "o"), "idw-only": ("C1", "s"), "trend-only": ("C2", "^")}
QUANTITIES = [("o2", "%"), ("co", "ppm"), ("co2", "%"), ("extinction", "1/m")]
# The side on which an error is unsafe: an underestimate of CO, CO2 and smoke, an overestimate of O2.
UNSAFE = {"o2": "+", "co": "−", "co2": "−", "extinction": "−"}


def rms(errors):
    return math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else float("nan")


def mean(errors):
    return sum(errors) / len(errors) if errors else float("nan")


def signed(v, digits=3):
    return ("+" if v > 0 else "") + fmt(v, digits)


def timing_of(rows, dataset, method):
    r = next((r for r in rows if r["dataset"] == dataset and r["method"] == method and
              not r["what"].startswith("FieldModel::Create")), None)
    return (num(r["us_per_prediction_median"]), int(r["predictions"])) if r else (float("nan"), 0)


def plot(memorial, fds_co, timing, out_dir):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    panels = ((axes[0], "memorial", memorial, "Memorial 615B leave-one-analyser-out, CO, t = 300–1200 s",
               "RMS error of CO (ppm)"),
              (axes[1], "fds", fds_co, "FDS model tunnel, 15 analyser positions, CO, mean of t = 30, 60, 120 s",
               "RMS error of CO on the truth lattice (ppm)"))
    for ax, dataset, errors, title, ylabel in panels:
        for m in METHODS:
            us, _ = timing_of(timing, dataset, m)
            us *= 4 if dataset == "fds" else 1  # the FDS timing is per quantity: four per point
            if m not in errors or not math.isfinite(us):
                continue
            color, marker = STYLE[m]
            ax.plot([us], [errors[m]], marker=marker, color=color, linestyle="none", markersize=9, label=m)
            ax.annotate(m, (us, errors[m]), fontsize=8, xytext=(5, 4), textcoords="offset points")
        ax.set_xscale("log")
        ax.margins(x=0.3)
        ax.set_xlabel("time per prediction (µs, CPU)" + (", all four quantities per point" if dataset == "fds" else ""))
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=9)
        ax.set_ylim(bottom=0)
        ax.grid(True, which="both", alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    return save(fig, out_dir, "gases.png")


def section(results_dir, out_dir):
    """The section's markdown (its plot written into out_dir); '' when the gas tables are absent."""
    loo = read_csv(os.path.join(results_dir, "gas_memorial_loo.csv"))
    if not loo:
        return ""
    meta = {r["key"]: r["value"] for r in read_csv(os.path.join(results_dir, "gas_meta.csv"))}
    timing = read_csv(os.path.join(results_dir, "gas_timing.csv"))
    lattice = read_csv(os.path.join(results_dir, "gas_fds.csv"))
    loso = read_csv(os.path.join(results_dir, "gas_fds_loso.csv"))
    dose = read_csv(os.path.join(results_dir, "gas_dose.csv"))
    md = []
    w = md.append

    w("\n## 5. Measured gases and smoke (issue 14)\n")
    w("How the analysers' values are spread between them. `blend`: the method before bdae0b4, rebuilt in the "
      "bench from the public core pieces (classic Shepard IDW of the live analysers, power 2, every analyser, "
      "Euclidean, blended with `DeriveFromTemperature(T)` by w = max(0, 1 − d/H), d the distance to the "
      "nearest live analyser, H the tunnel height). `calibrated`: the default since bdae0b4, through "
      "`FieldModel::At` (the instant's correlation on the local temperature rise plus an along-x term, its "
      "prior the experiment's calibration window, and the analysers' residuals spread by the tunnel IDW on plain "
      "values, faded to nothing at the residual radius the calibration chose by leaving each analyser out). "
      "Ablations from the public pieces: `idw-only` (the tunnel IDW, default `IdwOptions`, of the analysers "
      "alone, no temperature) and `trend-only` (the instant's fitted correlation alone, no residuals). "
      "Temperature: pile in every method (named by the bench; the server's default is now `trend`). Errors are predicted − measured; the "
      "unsafe side is an underestimate of CO, CO2 and smoke and an overestimate of O2. Times: thread CPU, "
      "each method as a whole (temperature interpolation included), models built with "
      "`knot_cache_bytes = 0` so that every prediction prepares its instant (the cache changes no answer: "
      f"{fmt(num(meta.get('memorial_knot_cache_vs_none_max_abs_ppm')))} ppm).\n")

    # --- (a) Memorial
    w("### (a) Memorial 615B: leave one CO analyser out\n")
    grid = [r for r in loo if r["set"] == "grid"]
    every = [r for r in loo if r["set"] == "all"]
    times = sorted({r["time_s"] for r in grid}, key=float)
    n_an = meta.get("memorial_analysers", "?")
    extrap = meta.get("memorial_extrapolated_predictions", "?")
    end_sensors = sorted({r["sensor"] for r in grid if r["end_station"] == "1"})
    extrap_sensors = sorted({r["sensor"] for r in grid if r["extrapolated"] == "1"})
    w(f"Each of the {n_an} CO analysers removed from a copy of the experiment in turn (118 thermocouples, pile), "
      "a `FieldModel` built on the copy (its calibration without the analyser), and CO predicted at the "
      f"analyser's position at t = {', '.join(times)} s ({len(grid) // len(METHODS)} predictions per method) "
      f"and at every one of its own sample times ({len(every) // len(METHODS)} predictions per method). {extrap} of the headline predictions are "
      f"extrapolation along x (the removed analyser lies beyond every remaining one: {', '.join(extrap_sensors)}); "
      f"{len(end_sensors)} analysers stand at an end station ({', '.join(end_sensors)}).\n")
    rows, memorial_rms = [], {}
    for m in METHODS:
        e = [num(r["error_ppm"]) for r in grid if r["method"] == m]
        ea = [num(r["error_ppm"]) for r in every if r["method"] == m]
        inner = [num(r["error_ppm"]) for r in grid if r["method"] == m and r["end_station"] == "0"]
        by_t = [rms([num(r["error_ppm"]) for r in grid if r["method"] == m and r["time_s"] == t]) for t in times]
        us, _ = timing_of(timing, "memorial", m)
        memorial_rms[m] = rms(e)
        rows.append([m, fmt(rms(e)), signed(mean(e)), f"{fmt(100 * sum(x < 0 for x in e) / len(e), 2)} %",
                     fmt(min(e)), fmt(max(abs(x) for x in e))] + [fmt(v) for v in by_t] +
                    [fmt(rms(inner)), fmt(rms(ea)), signed(mean(ea)), fmt(us)])
    w(table(["method", "RMS ppm", "mean signed ppm", "under-predicted", "worst under-prediction ppm", "max |e| ppm"] +
            [f"RMS t = {t} s" for t in times] +
            ["RMS without end stations", "RMS all sample times", "mean signed all times", "µs per prediction"], rows))
    create = next((r for r in timing if r["what"].startswith("FieldModel::Create")), None)
    w(f"\n`calibrated` (FieldModel::At) and the same method rebuilt from the public pieces (trend-only plus the "
      f"residuals spread by `IdwInterpolator`) differ by at most "
      f"{fmt(num(meta.get('memorial_calibrated_vs_rebuilt_max_abs_ppm')))} ppm, so the ablations are the "
      "default's own parts." +
      (f" Building the model (its calibration) costs {fmt(num(create['us_per_prediction_median']) / 1e3)} ms per "
       "held-out case, not counted in the time per prediction." if create else "") + "\n")
    # The worst cases, for the reading.
    worst = sorted((r for r in grid if r["method"] == "calibrated"), key=lambda r: -abs(num(r["error_ppm"])))[:3]
    if worst:
        w("\nLargest `calibrated` errors: " + "; ".join(
            f"{r['sensor']} (z = {r['z_m']} m) at {r['time_s']} s, {fmt(num(r['predicted_ppm']))} ppm predicted "
            f"against {fmt(num(r['measured_ppm']))} ppm" +
            "".join(f", {m} {fmt(num(o['predicted_ppm']))}" for m in METHODS if m != "calibrated"
                    for o in grid if o["method"] == m and o["sensor"] == r["sensor"] and o["time_s"] == r["time_s"])
            for r in worst) + ".\n")

    # --- (b) FDS
    fds_co = {}
    if lattice:
        ftimes = sorted({r["time_s"] for r in lattice}, key=float)
        w("\n### (b) FDS model tunnel: the lattice thinned to analyser stations\n")
        w(f"Analysers: the lattice's O2, CO, CO2 and extinction points at {meta.get('fds_analyser_layout', '?')} "
          f"({meta.get('fds_analysers', '?')} sensors: 5 stations 2 m apart, 3 heights, each with all four "
          "quantities), added to the 58 thermocouples; truth: the other "
          f"{meta.get('fds_truth_points_per_quantity', '?')} lattice points of each quantity (volume fractions as "
          "the importer converts them: % for O2 and CO2, ppm for CO). Each cell: RMS / mean signed error; the "
          "unsafe sign in brackets after the quantity.\n")
        rows = []
        for q, unit in QUANTITIES:
            for m in METHODS:
                cells = []
                for t in ftimes:
                    r = next((r for r in lattice if r["time_s"] == t and r["method"] == m and r["quantity"] == q), None)
                    cells.append(f"{fmt(num(r['rms']))} / {signed(num(r['mean_signed']))}" if r else "—")
                rows.append([f"{q} ({UNSAFE[q]})", unit, m] + cells)
            truth = [next((r for r in lattice if r["time_s"] == t and r["quantity"] == q), None) for t in ftimes]
            rows.append([f"{q}: truth mean / max", unit, ""] +
                        [f"{fmt(num(r['truth_mean']))} / {fmt(num(r['truth_max']))}" if r else "—" for r in truth])
        w(table(["quantity (unsafe sign)", "unit", "method"] + [f"t = {t} s" for t in ftimes], rows))
        for m in METHODS:
            e = [num(r["rms"]) for r in lattice if r["method"] == m and r["quantity"] == "co"]
            if e:
                fds_co[m] = sum(e) / len(e)
        w("\nTime per point for all four quantities on the 735-point truth lattice at t = 60 s: " +
          ", ".join(f"{m} {fmt(timing_of(timing, 'fds', m)[0] * 4)} µs" for m in METHODS) + ".\n")
        if loso:
            w("\nLeave one station out: each station's 12 analysers (3 heights × 4 quantities) removed in turn and "
              "predicted from the other four stations, at t = " + ", ".join(ftimes) + " s (the stations at x = 1.9 "
              "and 9.9 m are extrapolation). RMS / mean signed over every station, height and time:\n")
            rows = []
            for m in METHODS:
                line = [m]
                for q, _ in QUANTITIES:
                    e = [num(r["error"]) for r in loso if r["method"] == m and r["quantity"] == q]
                    e = [x for x in e if math.isfinite(x)]
                    line.append(f"{fmt(rms(e))} / {signed(mean(e))}")
                inner = [num(r["error"]) for r in loso if r["method"] == m and r["quantity"] == "co" and
                         r["end_station"] == "0"]
                line.append(fmt(rms(inner)))
                rows.append(line)
            w(table(["method"] + [f"{q} {u} ({UNSAFE[q]})" for q, u in QUANTITIES] + ["co RMS, inner stations"],
                    rows))

    # --- (c) dose
    if dose:
        w("\n### (c) FED along routes on the FDS model tunnel\n")
        w("`DoseMode::kFds` through `QueryRouteDose` (trapezoid, 1 s sub-steps) at head height z = 0.105 m on the "
          "centreline. Reference: a `FieldModel` with every lattice point of every quantity as a sensor (the 58 "
          "thermocouples, 750 temperatures, and 750 each of O2, CO, CO2 and K); FDS's own FED devices stand at "
          "x = 3.5, 5.5 and 9.5 m. `calibrated`: the thinned analysers of (b) through `QueryRouteDose`. `blend`: "
          "the same walk plan and `IntegrateDose`, its conditions from the blend at each sub-step, no FieldModel "
          "involved. The walk goes from x = 9.9 to 2.0 m leaving at 60 s at "
          f"{fmt(num(meta.get('fds_walk_speed_m_s')))} m/s: 1 m/s at full scale under Froude scaling for 1:"
          f"{fmt(num(meta.get('fds_scale_factor_assumed')))} (README: head height 1.6 m full scale ↔ 0.096 m). "
          "Relative error: (FED − reference) / reference, negative = the unsafe side.\n")
        routes = []
        for r in dose:
            if r["route"] not in routes:
                routes.append(r["route"])
        scales = []
        for r in dose:
            if r["scale"] not in scales:
                scales.append(r["scale"])

        def get(route, scale, method):
            return next((r for r in dose if r["route"] == route and r["scale"] == scale and r["method"] == method),
                        None)

        rows = []
        for route in routes:
            for scale in scales:
                ref = get(route, scale, "reference")
                cal = get(route, scale, "calibrated")
                bl = get(route, scale, "blend")
                lo = get(route, scale, "calibrated-band-low")
                hi = get(route, scale, "calibrated-band-high")
                if not ref:
                    continue
                dev = num(ref["fds_device_fed"])
                rows.append([route, scale, ref["steps"], fmt(num(ref["fed"]), 4),
                             fmt(dev, 4) if math.isfinite(dev) else "—",
                             f"{fmt(num(cal['fed']), 4)} ({signed(100 * num(cal['fed_rel_error']), 3)} %)" if cal else "—",
                             f"{fmt(num(lo['fed']), 4)} – {fmt(num(hi['fed']), 4)}"
                             + (" (holds it)" if num(lo["fed"]) <= num(ref["fed"]) <= num(hi["fed"]) else " (misses it)")
                             if lo and hi else "—",
                             f"{fmt(num(bl['fed']), 4)} ({signed(100 * num(bl['fed_rel_error']), 3)} %)" if bl else "—",
                             fmt(num(cal["ms_median"])) if cal else "—", fmt(num(bl["ms_median"])) if bl else "—",
                             fmt(num(ref["ms_median"]))])
        w(table(["route", "scale", "sub-steps", "reference FED", "FDS device FED", "calibrated FED (error)",
                 "calibrated 1-σ band (reference in it?)", "blend FED (error)", "calibrated ms", "blend ms",
                 "reference ms (one call)"], rows))
        w(f"\nThe importer gives the FDS run scale `{meta.get('fds_scale_as_imported', '?')}` (FDS states no model "
          "scale), so as imported the dose is integrated over model seconds; marked as model scale 1:"
          f"{fmt(num(meta.get('fds_scale_factor_assumed')))}, `QueryRouteDose` integrates over full-scale time "
          "(t·√N) and every FED grows by √N with the relative errors unchanged: the concentrations are not "
          "scaled, only the exposure time. `calibrated` times are with the model's knot cache warm from the "
          "timing's first call (as a server's repeated queries), `blend` prepares every sub-step afresh. The band: "
          "`DoseQuery::band` with 1 error estimate (docs/science.md, \"The FED band\").\n")

    w("\n![gases](" + plot(memorial_rms, fds_co, timing, out_dir) + ")\n")
    return "\n".join(md)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: report_gas.py RESULTS OUT_DIR")
    os.makedirs(sys.argv[2], exist_ok=True)
    print(section(sys.argv[1], sys.argv[2]))
