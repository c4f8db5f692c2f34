"""Checks that a run which did not finish `ok` (failed, exploded, timed out, crashed, skipped)
reaches docs/benchmarks.md as its status only, never as a number or a ratio: the page is written
twice from sweeps that differ only in such runs' numbers, and must come out the same.

    python3 tests/bench/report/test_report.py"""

import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_report  # noqa: E402
import plots  # noqa: E402
from results import Info, Run, ScalingPoint  # noqa: E402

FAILURES = ["exploded", "error: no such shape", "timed out after 90 s",
            "crashed: signal 11 (Segmentation fault)", "skipped: over the time budget at a coarser dt"]
ENGINES = ("tumble", "bullet")
PRESETS = [("default", (30, 60)), ("accurate", (30, 60)), ("substeps4", (60,))]
STAGES = ("collide", "solve")
FACTS = {k: k for k in ("cpu", "cores", "memory", "os", "compiler", "commit", "date", "load")}


def scenes():
    """(scene, the engine whose runs all fail there, how): one all-ok scene, then each failure
    on each side, the targets' scenes among them."""
    cases = [("tower", None, None), ("pyramid", "tumble", FAILURES[0]),
             ("spherepile", "bullet", FAILURES[1])]
    for i, failure in enumerate(FAILURES):
        cases += [(f"{engine}_fails_{i}", engine, failure) for engine in ENGINES]
    return cases


def sweep(failed_number):
    """Every number of a run that did not finish is `failed_number`; an ok run's are fixed."""
    runs, info = [], Info(versions={e: "1" for e in ENGINES})
    for scene, failing, failure in scenes():
        info.scenes[scene] = {"answer": "known", "bodies": "2", "anisotropic_bodies": "0"}
        info.needs[scene] = {"contacts": True}
        for engine in ENGINES:
            info.presets[(engine, scene)] = [(name, name) for name, _ in PRESETS]
            for preset, rates in PRESETS:
                for rate in rates:
                    ok = engine != failing
                    x = (0.5 if engine == "tumble" else 1.0) if ok else failed_number
                    stages = {s: x / 4 for s in STAGES} if engine == "tumble" else {}
                    runs.append(Run(engine, scene, preset, 1.0 / rate, 10,
                                    "ok" if ok else failure, x, x, x, "drift", "m", x,
                                    {"energy_drift_rel": x}, stages))
    scaling = []
    for bodies, status in ((100, "ok"), (1000, FAILURES[2]), (3000, "ok")):
        x = 0.2 * bodies if status == "ok" else failed_number
        scaling.append(ScalingPoint("tumble", bodies, 5, x, x / bodies, status,
                                    {s: x / 4 for s in STAGES}))
    scaling.append(ScalingPoint("bullet", 100, 5, failed_number, failed_number / 100,
                                FAILURES[3]))
    return runs, scaling, info


def page(failed_number):
    runs, scaling, info = sweep(failed_number)
    with tempfile.TemporaryDirectory() as docs:
        make_report.Report(runs, scaling, info, FACTS, "1", "").write(docs, docs)
        with open(os.path.join(docs, "benchmarks.md")) as f:
            return f.read()


class FailedRunsShowTheirStatus(unittest.TestCase):
    def setUp(self):
        # The page's text is under test, not gnuplot.
        self.plots = plots.scene_plot, plots.scaling_plot
        plots.scene_plot = plots.scaling_plot = lambda *args: False

    def tearDown(self):
        plots.scene_plot, plots.scaling_plot = self.plots

    def test_no_number_of_a_failed_run_reaches_the_page(self):
        self.assertEqual(page(777.0), page(1.0 / 777.0))

    def test_each_failure_is_named(self):
        text = page(777.0)
        for failure in FAILURES:
            self.assertIn(failure, text)
        self.assertIn("0.50x", text)  # the ok runs' ratios are there to be compared
        self.assertIn("Where Tumble's step goes", text)


if __name__ == "__main__":
    unittest.main()
