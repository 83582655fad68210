#!/usr/bin/python3
"""bench/report.py on a small committed results folder, its markdown compared with a committed copy.

bench/testdata/report/results/ is docs/bench/results cut down (every table there, the large ones
to a few piles, analysers and stations; the Google Benchmark files to their medians), and
expected.md is what report.py wrote from it. Two rows depend on the machine that runs the report,
not on the results (the kernel, and the Python, NumPy and SciPy versions): they are compared by
their labels only. The plots are checked to exist and be PNG files, not compared byte for byte
(Matplotlib's rendering changes between versions).

Run: bench/test_report.py (or python3 -m unittest bench/test_report.py). report.py runs under
TS_BENCH_PYTHON, default /usr/bin/python3 as in bench/run, which needs NumPy, SciPy and Matplotlib
(deploy/packages-bench.txt); without them the test is skipped and says so.
After a deliberate change to the report: bench/report.py bench/testdata/report/results OUT, then
copy OUT/speed-vs-error.md over bench/testdata/report/expected.md and read the diff.
"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "testdata", "report")
PYTHON = os.environ.get("TS_BENCH_PYTHON", "/usr/bin/python3")
# The table rows whose values come from the machine running report.py, not from the results.
MACHINE_ROWS = re.compile(r"^\| (OS, kernel|Python, NumPy, SciPy) \|.*$", re.MULTILINE)


def machine_free(markdown):
    return MACHINE_ROWS.sub(lambda m: f"| {m.group(1)} | (this machine) |", markdown)


class ReportTest(unittest.TestCase):
    def setUp(self):
        probe = subprocess.run([PYTHON, "-c", "import matplotlib, numpy, scipy"], capture_output=True, text=True)
        if probe.returncode != 0:
            self.skipTest(f"{PYTHON} lacks NumPy, SciPy or Matplotlib (deploy/packages-bench.txt): "
                          f"{probe.stderr.strip().splitlines()[-1:]}")

    def test_report_matches_the_committed_output(self):
        with tempfile.TemporaryDirectory() as out:
            run = subprocess.run([PYTHON, os.path.join(HERE, "report.py"), os.path.join(DATA, "results"), out],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertEqual(run.stdout, "")
            md_path = os.path.join(out, "speed-vs-error.md")
            self.assertEqual(run.stderr, f"report: wrote {md_path}\n")
            with open(md_path, encoding="utf-8") as f:
                got = f.read()
            with open(os.path.join(DATA, "expected.md"), encoding="utf-8") as f:
                want = f.read()
            self.assertEqual(len(MACHINE_ROWS.findall(want)), 2)
            self.maxDiff = None
            self.assertEqual(machine_free(got), machine_free(want))
            plots = re.findall(r"!\[[^]]*\]\(([^)]+\.png)\)", got)
            self.assertEqual(sorted(plots), sorted(f for f in os.listdir(out) if f.endswith(".png")))
            for name in plots:
                with open(os.path.join(out, name), "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", name)


if __name__ == "__main__":
    unittest.main()
