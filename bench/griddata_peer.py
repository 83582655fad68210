#!/usr/bin/python3
"""The peer an engineer would script instead: SciPy's griddata on the same sensors and points.

Reads the cases ts_bench_speed_error dumped (manifest.csv; per case a sensors CSV and a targets file
of little-endian float64 quadruples x, y, z, truth) and writes one CSV row per case and method, in
the columns of the C++ interpolation table, timed with the thread's CPU clock like the C++ side.

Methods:
  griddata-linear   griddata(method="linear"); NaN outside the sensors' convex hull is filled with
                    griddata(method="nearest") (what an engineer does next; the fill is timed too)
  griddata-nearest  griddata(method="nearest")
  rbf-tps           RBFInterpolator(kernel="thin_plate_spline") (exact, with its degree-1 polynomial), fitted
                    and evaluated per call: the reference of the trend method's target
Sensors that span no extent along an axis (e.g. Memorial's, all on the centreline y = 0) make the
3-D Delaunay triangulation degenerate; that axis is dropped (a 2-D x-z griddata), as noted per row.
"""
import argparse
import csv
import os
import sys
import time

import numpy as np
from scipy.interpolate import RBFInterpolator, griddata

FLAT_M = 1e-3  # an axis the sensors span less than this is dropped


def timed(fn, budget_s, min_repeats=5, max_repeats=51):
    """Median and minimum thread CPU time of fn() after one warm-up call, and its last result."""
    c0 = time.thread_time()
    result = fn()
    warm = time.thread_time() - c0
    min_repeats = 3 if warm > 1.0 else min_repeats
    cpu, wall, spent = [], [], 0.0
    while len(cpu) < min_repeats or (spent < budget_s and len(cpu) < max_repeats):
        w0, c0 = time.perf_counter(), time.thread_time()
        result = fn()
        c = time.thread_time() - c0
        wall.append(time.perf_counter() - w0)
        cpu.append(c)
        spent += c
    return float(np.median(cpu)), float(np.min(cpu)), float(np.median(wall)), len(cpu), result


def linear_filled(points, values, xi):
    out = griddata(points, values, xi, method="linear")
    outside = np.isnan(out)
    if outside.any():
        out[outside] = griddata(points, values, xi[outside], method="nearest")
    return out, outside


def thin_plate(points, values, xi, chunk=50000):
    """SciPy's thin-plate RBF, evaluated in chunks so that a 1M-point grid stays within memory."""
    f = RBFInterpolator(points, values, kernel="thin_plate_spline")
    return np.concatenate([f(xi[i:i + chunk]) for i in range(0, len(xi), chunk)]) if len(xi) else np.zeros(0)


def score(predicted, truth):
    ok = np.isfinite(truth)
    if not ok.any():
        return float("nan"), float("nan"), 0
    err = np.abs(predicted[ok] - truth[ok])
    err[~np.isfinite(err)] = np.inf  # a non-finite prediction counts against the method
    return float(np.sqrt(np.mean(err * err))), float(np.max(err)), int(ok.sum())


def run_case(cases_dir, row, budget_s):
    sensors = np.loadtxt(os.path.join(cases_dir, row["sensors_file"]), delimiter=",", skiprows=1, ndmin=2)
    targets = np.fromfile(os.path.join(cases_dir, row["targets_file"]), dtype="<f8").reshape(-1, 4)
    keep = [a for a in range(3) if np.ptp(sensors[:, a]) >= FLAT_M]
    dims = "".join("xyz"[a] for a in keep)
    points, values = sensors[:, keep], sensors[:, 3]
    xi, truth = np.ascontiguousarray(targets[:, keep]), targets[:, 3]
    runs = [("griddata-linear", lambda: linear_filled(points, values, xi)),
            ("griddata-nearest", lambda: (griddata(points, values, xi, method="nearest"), np.zeros(len(xi), bool))),
            ("rbf-tps", lambda: (thin_plate(points, values, xi), np.zeros(len(xi), bool)))]
    out = []
    for name, fn in runs:
        med, mn, wall, reps, (pred, outside) = timed(fn, budget_s)
        rms, mx, n = score(pred, truth) if row["scored"] == "1" else (float("nan"), float("nan"), 0)
        out.append((name, med, mn, wall, reps, rms, mx, n, 1.0 - float(outside.mean()), dims))
    return out, len(values)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cases", help="the folder ts_bench_speed_error --cases wrote")
    ap.add_argument("out", help="the CSV to write")
    ap.add_argument("--budget", type=float, default=0.4, help="seconds of repeats per timing")
    args = ap.parse_args()
    with open(os.path.join(args.cases, "manifest.csv"), newline="") as f:
        manifest = list(csv.DictReader(f))
    with open(args.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["dataset", "case", "method", "grid_label", "cells", "fields", "sensors", "median_ms", "min_ms",
                    "wall_ms", "repeats", "rms", "max", "n_scored", "hull_coverage", "dims"])
        for row in manifest:
            results, n_sensors = run_case(args.cases, row, args.budget)
            for name, med, mn, wall, reps, rms, mx, n, cover, dims in results:
                w.writerow([row["dataset"], row["case"], name, row["grid_label"], row["n_targets"], 1, n_sensors,
                            med * 1e3, mn * 1e3, wall * 1e3, reps, rms, mx, n, cover, dims])
            f.flush()
    print(f"griddata_peer: {len(manifest)} cases", file=sys.stderr)


if __name__ == "__main__":
    main()
