"""Writes docs/benchmarks.md and docs/images/bench-*.png from tumble_bench's CSV files, and
copies those files to docs/benchmarks/ beside the page.

Run by make-report.sh; every number in the report comes from the CSV files of that run."""

import argparse
import math
import os
import shutil

import plots
from results import machine, read_info, read_runs, read_scaling

PEER_ORDER = ["bullet", "ode", "mujoco"]
# Errors below this are round-off: two runs under it are equally exact.
ROUND_OFF = 1e-12
SWEEP_RATE = 60
# The CSV files the report is made from, committed beside it in docs/benchmarks/.
CSV_FILES = {"bench.csv": "one row per run", "bench-scaling.csv": "one row per scaling point",
             "bench-info.csv": "versions, presets, substitutions and scene facts"}
DATA_DIR = "benchmarks"


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    return f"{value:.{digits}g}"


def short(status):
    """The kind of failure only ("error", "timed out after 90 s", ...): the scene's own table
    has the whole message."""
    return status.split(":")[0]


def ratio(value):
    return "n/a" if value is None else f"{value:.2f}x"


def stage_names(rows):
    """Every stage the rows time, in the CSV's order (the order the step runs them)."""
    names = []
    for r in rows:
        names += [n for n in r.stages if n not in names]
    return names


def stage_cells(row, names):
    """ms/step, each stage's ms per step with its share of that, and the time no stage covers;
    a failed row shows its status instead."""
    if row.status != "ok" or row.ms_per_step <= 0:
        return [short(row.status)] + ["-"] * (len(names) + 1)

    def share(ms):
        return f"{fmt(ms)} ({100 * ms / row.ms_per_step:.1f}%)"
    return ([fmt(row.ms_per_step, 4)] + [share(row.stages[n]) if n in row.stages else "-"
                                         for n in names]
            + [share(row.ms_per_step - sum(row.stages.values()))])


class Report:
    def __init__(self, runs, scaling, info, facts, runtime, args):
        self.runs, self.scaling, self.info, self.facts = runs, scaling, info, facts
        self.runtime, self.args = runtime, args
        present = {r.engine for r in runs} | {p.engine for p in scaling} | set(info.versions)
        self.peers = [p for p in PEER_ORDER if p in present]
        self.engines = ["tumble"] + self.peers
        self.scenes = list(info.scenes) or sorted({r.scene for r in runs})
        self.lines = []

    # --- lookups ---------------------------------------------------------------------------
    def select(self, scene, engine=None, preset=None, rate=None, ok=True):
        return [r for r in self.runs if r.scene == scene and (engine is None or r.engine == engine)
                and (preset is None or r.preset == preset) and (rate is None or r.rate == rate)
                and (not ok or r.ok)]

    def one(self, scene, engine, preset, rate):
        found = self.select(scene, engine, preset, rate, ok=False)
        return found[0] if found else None

    def preset_with(self, engine, scene, word):
        for name, description in self.info.presets.get((engine, scene), []):
            if word.lower() in description.lower() or word.lower() in name.lower():
                return name
        return None

    def equal_error(self, scene, peer):
        """Over the peer's Pareto front (its runs that no other run of it beats on both cost
        and error), the cost ratio Tumble / peer of the cheapest Tumble run at least as
        accurate: the lowest and highest ratio, and how many front points Tumble cannot reach."""
        mine = self.select(scene, "tumble")
        theirs = self.select(scene, peer)
        front = [p for p in theirs if not any(
            q is not p and q.cost <= p.cost and q.error <= p.error and
            (q.cost < p.cost or q.error < p.error) for q in theirs)]
        ratios, unmatched = [], 0
        for p in front:
            matching = [t.cost for t in mine if max(t.error, ROUND_OFF) <= max(p.error, ROUND_OFF)]
            if not matching:
                unmatched += 1
            elif p.cost > 0:
                ratios.append(min(matching) / p.cost)
        return ratios, unmatched, len(front)

    def best_peer_error(self, scene, rate):
        candidates = [r for p in self.peers for r in self.select(scene, p, rate=rate)]
        return min(candidates, key=lambda r: r.error) if candidates else None

    # --- writing ---------------------------------------------------------------------------
    def out(self, text=""):
        self.lines.append(text)

    def table(self, header, rows):
        self.out("| " + " | ".join(header) + " |")
        self.out("|" + "|".join("---" for _ in header) + "|")
        for row in rows:
            self.out("| " + " | ".join(row) + " |")
        self.out()

    def write_header(self):
        f = self.facts
        self.out("# Benchmarks: speed against error")
        self.out()
        self.out("Generated by `tests/bench/report/make-report.sh` (do not edit by hand): it builds "
                 "`tumble_bench` in Release, runs every scene on Tumble and on each peer engine "
                 "that is installed, and writes this page and `docs/images/bench-*.png` from the "
                 "CSV files of that run. Every number below comes from that run.")
        self.out()
        quick = " (`" + self.args + "`)" if self.args else ""
        self.out(f"This run{quick}: {self.runtime} s of benchmarks, on")
        self.out()
        self.table(["", ""], [
            ["CPU", f"{f['cpu']}, {f['cores']} cores"], ["memory", f["memory"]], ["OS", f["os"]],
            ["compiler", f["compiler"]], ["Tumble commit", f["commit"]], ["date", f["date"]],
            ["load average as the run began (1, 5, 15 min)", f.get("load", "unknown")]] +
            [[f"{e} version", self.info.versions.get(e, "not built")] for e in self.engines])
        self.out("Each scene has a known answer (analytic, or an RK4 reference computed in the "
                 "harness) and one primary **error** against it. **Cost** is wall seconds spent in "
                 "the engine's step calls per simulated second (the harness's own reading of "
                 "states is not timed); ms/step is the same time per step. A run whose states go "
                 "non-finite or fly beyond 1 km is recorded as `exploded`; an exception from an "
                 "adapter as `error`. Each run is a child process, so an engine that crashes "
                 "(`crashed: signal ...`) or runs past 90 s (`timed out`) loses that row only; "
                 "to bound the sweep's time, a preset whose run took over 20 s is not run at "
                 "finer steps, and an engine that has spent 180 s on a scene runs no more of its "
                 "presets there (`skipped: ...`). A run shorter than 50 ms is timed up to 5 more "
                 "times and the fastest kept. `default` and `accurate` presets run at dt = 1/30, 1/60, "
                 "1/120 and 1/240 s; the other presets (a sweep of substeps, iterations, solver "
                 "and integrator) at 1/60 s. Ratios are Tumble's cost divided by the peer's: "
                 "below 1 means Tumble is faster. A run that did not finish `ok` shows its status "
                 "in place of its numbers and enters no ratio.")
        self.out()
        files = ", ".join(f"[`{DATA_DIR}/{name}`]({DATA_DIR}/{name}) ({what})"
                          for name, what in CSV_FILES.items())
        self.out(f"The CSV files this page was made from are committed beside it: {files}. Rows "
                 "of Tumble also carry its own timing of each stage of its step, one "
                 "`stage_<name>_ms` column per stage (the mean over the timed steps of the "
                 "repetition whose time was kept; blank for the peers, which time no stages).")
        self.out()
        if not self.peers:
            self.out("**No peer engine was built in this run**, so the comparisons below are "
                     "empty: install Bullet, ODE or MuJoCo and rerun the command.")
            self.out()

    def write_headline(self):
        self.out("## Headline: Tumble against each peer at dt = 1/60 s, default presets")
        self.out()
        header = ["scene", "error measure", "Tumble error", "Tumble cost"]
        for p in self.peers:
            header += [f"{p} error", f"Tumble / {p} cost"]
        rows = []
        for scene in self.scenes:
            t = self.one(scene, "tumble", "default", SWEEP_RATE)
            if t is None:
                continue
            row = [scene, f"{t.error_name} ({t.error_unit})", fmt(t.error) if t.ok else short(t.status),
                   fmt(t.cost, 4) if t.ok else "-"]
            for p in self.peers:
                r = self.one(scene, p, "default", SWEEP_RATE)
                if r is None:
                    row += ["not run", "n/a"]
                else:
                    row += [fmt(r.error) if r.ok else short(r.status),
                            ratio(t.cost / r.cost) if r.ok and t.ok and r.cost > 0 else "n/a"]
            rows.append(row)
        self.table(header, rows)

    def write_summary(self):
        self.out("## Where Tumble is ahead and where it is behind")
        self.out()
        self.out("*Accuracy*: Tumble's default at 1/60 s against the most accurate run of any "
                 "peer at 1/60 s (any preset). *Speed at equal error*: for every run on a peer's "
                 "Pareto front (no other run of that peer is both cheaper and more accurate), the "
                 "cheapest Tumble run (any preset, any dt) at least as accurate; the range of "
                 "those cost ratios Tumble / peer, and how many front points no Tumble run "
                 "reaches.")
        self.out()
        header = ["scene", "Tumble default", "best peer run", "accuracy"]
        header += [f"equal error vs {p}" for p in self.peers]
        rows = []
        ahead, behind = [], []
        for scene in self.scenes:
            t = self.one(scene, "tumble", "default", SWEEP_RATE)
            best = self.best_peer_error(scene, SWEEP_RATE)
            if t is None:
                continue
            if best is None:
                verdict = "no peer ran"
            elif not t.ok:
                verdict = "behind"
            else:
                verdict = ("ahead" if max(t.error, ROUND_OFF) <= max(best.error, ROUND_OFF)
                           else "behind")
            row = [scene, fmt(t.error) if t.ok else short(t.status),
                   f"{fmt(best.error)} ({best.engine} {best.preset})" if best else "n/a", verdict]
            speed_ok = True
            for p in self.peers:
                ratios, unmatched, total = self.equal_error(scene, p)
                cell = (f"{min(ratios):.2f}x to {max(ratios):.2f}x" if len(ratios) > 1
                        else ratio(ratios[0]) if ratios else "n/a")
                if unmatched:
                    cell += f", {unmatched} of {total} unreached"
                    speed_ok = False
                if not ratios or max(ratios) > 1.0:
                    speed_ok = False
                row.append(cell)
            rows.append(row)
            if best is not None:
                (ahead if verdict == "ahead" and speed_ok else behind).append(scene)
        self.table(header, rows)
        if self.peers:
            self.out(f"Ahead on both counts (at least as accurate as the best peer, and at equal "
                     f"error at least as fast as every peer): {', '.join(ahead) or 'none'}. "
                     f"Behind on at least one: {', '.join(behind) or 'none'}.")
            self.out()

    def write_targets(self):
        self.out("## Targets")
        self.out()
        bullets = []
        d = self.one("dzhanibekov", "tumble", "default", SWEEP_RATE)
        if d is not None and d.ok:
            drift = d.figures.get("energy_drift_rel")
            l_drift = d.figures.get("L_vector_drift_rel")
            text = (f"dzhanibekov at 1/60 s: Tumble's energy drift {fmt(drift)}, |L| vector drift "
                    f"{fmt(l_drift)} (target 1e-10: {'met' if l_drift is not None and l_drift <= 1e-10 else 'not met'})")
            rk4 = self.preset_with("mujoco", "dzhanibekov", "RK4")
            m = self.one("dzhanibekov", "mujoco", rk4, SWEEP_RATE) if rk4 else None
            if m is not None and m.ok:
                md = m.figures.get("energy_drift_rel")
                text += (f"; MuJoCo `{rk4}` (RK4) drifts {fmt(md)}: "
                         f"{'no worse' if drift is not None and md is not None and drift <= max(md, ROUND_OFF) else 'worse'}")
            else:
                text += "; MuJoCo RK4 not measured"
            b = self.one("dzhanibekov", "bullet", "default", SWEEP_RATE)
            if b is not None and b.ok:
                text += (f"; cost per step {d.ms_per_step:.4f} ms against Bullet's "
                         f"{b.ms_per_step:.4f} ms ({ratio(d.ms_per_step / b.ms_per_step)})")
            else:
                text += "; Bullet not measured"
            bullets.append(text + ".")
        for scene in ("pyramid20", "spherepile"):
            t = self.one(scene, "tumble", "default", SWEEP_RATE)
            b = self.one(scene, "bullet", "default", SWEEP_RATE)
            if t is None:
                continue
            if not t.ok:
                bullets.append(f"{scene} at 1/60 s: Tumble's run is `{t.status}`.")
                continue
            if b is None or not b.ok:
                bullets.append(f"{scene}: Bullet {'not run' if b is None else short(b.status)}; "
                               f"Tumble {t.ms_per_step:.3f} ms/step, {t.error_name} "
                               f"{fmt(t.error)} {t.error_unit}.")
                continue
            r = t.ms_per_step / b.ms_per_step
            bullets.append(f"{scene} at 1/60 s: Tumble {t.ms_per_step:.3f} ms/step against Bullet's "
                           f"{b.ms_per_step:.3f} ({ratio(r)}, target 1.0x: {'met' if r <= 1.0 else 'not met'}); "
                           f"{t.error_name} {fmt(t.error)} against {fmt(b.error)} {t.error_unit} "
                           f"({'lower' if t.error <= b.error else 'higher'}).")
        points = {p.bodies: p for p in self.scaling if p.engine == "tumble" and p.status == "ok"}
        if 1000 in points and max(points) > 1000:
            top = max(points)
            growth = points[top].ms_per_step_per_body / points[1000].ms_per_step_per_body
            bullets.append(f"Scaling: Tumble's ms/step/body at {top} bodies is {growth:.2f} times "
                           f"that at 1000 (flat would be 1.00).")
            if "collide" in points[top].stages and "collide" in points[1000].stages:
                per_body = {n: points[n].stages["collide"] / n for n in (1000, top)}
                if per_body[1000] > 0:
                    bullets.append(f"Scaling: the collide stage costs {per_body[top] * 1e3:.3f} us "
                                   f"per body at {top} bodies against {per_body[1000] * 1e3:.3f} at "
                                   f"1000 ({per_body[top] / per_body[1000]:.2f} times; target at "
                                   f"most 1.30).")
        bullets.append("Every scene: see the summary above, which marks each scene ahead or "
                       "behind on accuracy and on speed at equal error.")
        for b in bullets:
            self.out(f"- {b}")
        self.out()

    def write_needs(self):
        self.out("## Model only what a scene needs")
        self.out()
        self.out("What each scene needs, what Tumble's default does there, and what it costs "
                 "Tumble to switch on work the scene does not need (cost of the preset / cost of "
                 "`default`, both at 1/60 s, with the error the preset reaches). Tumble skips the "
                 "gyroscopic term by itself for bodies with isotropic inertia (cubes, spheres), so "
                 "`symplectic4` or `implicit_gyroscopic` on such a scene costs the price of the "
                 "integrator's bookkeeping only. Friction rows are always built for every contact "
                 "(with mu = 0 their bound is zero), so `friction_on` measures the cost of friction "
                 "that does change the answer. The speculative margin (0.02 m, grown with speed) "
                 "is always on and cannot be switched off. Island sleeping is off by default; "
                 "`sleeping_on` shows what it costs (islands rebuilt every step) or saves (a "
                 "settled pile stops being solved) within these short runs.")
        self.out()
        extras = ["tutorial", "implicit_gyroscopic", "symplectic4", "substeps4", "substeps16",
                  "sleeping_on", "friction_on"]
        header = ["scene", "needs", "gyroscopic work in default"] + [f"`{e}`" for e in extras]
        rows = []
        for scene in self.scenes:
            needs = self.info.needs.get(scene, {})
            wanted = ", ".join(k for k, v in needs.items() if v) or "nothing"
            aniso = int(self.info.scenes.get(scene, {}).get("anisotropic_bodies", "0"))
            gyro = (f"on ({aniso} {'body' if aniso == 1 else 'bodies'})" if aniso
                    else "skipped (isotropic)")
            base = self.one(scene, "tumble", "default", SWEEP_RATE)
            row = [scene, wanted, gyro]
            for e in extras:
                row.append(self.against_default(
                    self.one(scene, "tumble", e, SWEEP_RATE), base,
                    lambda r, cost: f"{ratio(cost)} (err {fmt(r.error)})"))
            rows.append(row)
        self.table(header, rows)

    @staticmethod
    def against_default(run, base, cell):
        """A table cell for a Tumble preset's run: `cell(run, cost relative to default)` where both
        ran, else what stands in for the number ("-" not run, the status of a failed run, "n/a"
        without a default to compare with)."""
        if run is None:
            return "-"
        if not run.ok:
            return short(run.status)
        if base is None or not base.ok or base.cost <= 0:
            return "n/a"
        return cell(run, run.cost / base.cost)

    def write_stiffness(self):
        """The stacks' sag against the cost of the substeps that stiffen their contacts."""
        presets = ["default", "stiff12", "stiff", "accurate"]
        targets = {"tower": 1e-3, "mass_ratio": 2e-3, "pyramid20": 3e-3}
        rows = []
        for scene in ("tower", "mass_ratio", "pyramid", "pyramid20"):
            base = self.one(scene, "tumble", "default", SWEEP_RATE)
            if base is None:
                continue
            row = [scene, fmt(targets[scene]) if scene in targets else "-"]
            for name in presets:
                row.append(self.against_default(
                    self.one(scene, "tumble", name, SWEEP_RATE), base,
                    lambda r, cost: f"err {fmt(r.error)}, {ratio(cost)}"))
            rows.append(row)
        if not rows:
            return
        self.out("## Stiffer stacks: error against cost")
        self.out()
        self.out("A loaded soft contact settles `W / (m omega^2)` deep, and its frequency is capped "
                 "at an eighth of the substep rate (docs/solver.md, section 2b), so stiffer stacks "
                 "take more substeps. Tumble's stacking scenes at dt = 1/60 s: the error (m, the "
                 "largest drift or sink) and the cost relative to `default`. `stiff12` is 12 "
                 "substeps at 90 Hz, `stiff` 16 substeps at 120 Hz, `accurate` 16 at 120 Hz with "
                 "two iterations and two relax passes and the fourth-order integrator. The target "
                 "column is the sag a stack should stay within.")
        self.out()
        self.table(["scene", "target (m)"] + [f"`{p}`" for p in presets], rows)

    def write_threads(self):
        rows = []
        for scene in self.scenes:
            one = self.one(scene, "tumble", "default", SWEEP_RATE)
            two = self.one(scene, "tumble", "threads2", SWEEP_RATE)
            if one is None or two is None:
                continue
            if not one.ok or not two.ok:
                rows.append([scene, fmt(one.ms_per_step, 4) if one.ok else short(one.status),
                             fmt(two.ms_per_step, 4) if two.ok else short(two.status), "-"])
                continue
            rows.append([scene, fmt(one.ms_per_step, 4), fmt(two.ms_per_step, 4),
                         f"{one.ms_per_step / two.ms_per_step:.2f}x"])
        if not rows:
            return
        self.out("## Threads")
        self.out()
        self.out("Tumble's default preset on one thread (every other Tumble row of this page is on "
                 "one thread too, as the peers are) and on two (`threads2`), at dt = 1/60 s. The "
                 "states are the same bit for bit, so the error is too. Today the threads share out "
                 "the collision stage's narrowphase work only; the solver's passes run on one "
                 "thread, several constraints at a time in SIMD lanes (docs/solver.md, section "
                 "2e).")
        self.out()
        self.table(["scene", "ms/step, 1 thread", "ms/step, 2 threads", "speed-up"], rows)

    def write_stages(self):
        self.out("## Where Tumble's step goes")
        self.out()
        defaults = [r for r in self.runs if r.engine == "tumble" and r.preset == "default"
                    and r.rate == SWEEP_RATE]
        names = stage_names(defaults)
        if not names:
            self.out("This run's CSV has no stage timings for Tumble.")
            self.out()
            return
        self.out("Tumble's default preset at dt = 1/60 s, each stage of its step as the engine "
                 "times it (`World::profile()`, the CSV's `stage_<name>_ms` columns), in the "
                 "order the step runs them: ms per step and the share of the step's ms/step as "
                 "the harness timed it. `rest` is the time in the step call that no stage covers "
                 "(the stage timers themselves, the call).")
        self.out()
        rows = []
        for scene in self.scenes:
            t = self.one(scene, "tumble", "default", SWEEP_RATE)
            if t is not None:
                rows.append([scene] + stage_cells(t, names))
        self.table(["scene", "ms/step"] + [f"`{n}`" for n in names] + ["rest"], rows)

    def write_scene(self, scene, image_dir, work_dir):
        facts = self.info.scenes.get(scene, {})
        self.out(f"### {scene}")
        self.out()
        bodies = facts.get("bodies", "?")
        self.out(f"{facts.get('answer', '')} ({bodies} {'body' if bodies == '1' else 'bodies'}, "
                 f"static ones included).")
        subs = [f"{p}: {self.info.substitutions[(p, scene)]}" for p in self.peers
                if (p, scene) in self.info.substitutions]
        if subs:
            self.out()
            self.out("Stand-ins: " + "; ".join(subs) + ".")
        self.out()
        image = f"bench-{scene}.png"
        if plots.scene_plot(scene, self.runs, self.engines, work_dir,
                            os.path.join(image_dir, image)):
            self.out(f"![{scene}: cost against error](images/{image})")
            self.out()
        order = {e: i for i, e in enumerate(self.engines)}
        preset_order = {}
        for e in self.engines:
            for i, (name, _) in enumerate(self.info.presets.get((e, scene), [])):
                preset_order[(e, name)] = i
        rows = []
        for r in sorted(self.select(scene, ok=False),
                        key=lambda r: (order.get(r.engine, 99),
                                       preset_order.get((r.engine, r.preset), 99), r.rate)):
            if not r.ok:
                rows.append([r.engine, r.preset, f"1/{r.rate}", r.status] +
                            ["-"] * (3 + len(self.peers)) + [""])
                continue
            row = [r.engine, r.preset, f"1/{r.rate}", r.status, fmt(r.error),
                   fmt(r.cost, 4), fmt(r.ms_per_step, 4)]
            for p in self.peers:
                base = self.one(scene, p, "default", r.rate)
                row.append(ratio(r.cost / base.cost) if base and base.ok and base.cost > 0
                           and r.engine != p else "")
            row.append("; ".join(f"{k} {fmt(v)}" for k, v in r.figures.items()))
            rows.append(row)
        unit = rows and self.select(scene, ok=False)[0]
        name = f"{unit.error_name} ({unit.error_unit})" if unit else "error"
        self.table(["engine", "preset", "dt", "status", name, "wall s / sim s", "ms/step"] +
                   [f"vs {p} default" for p in self.peers] + ["figures"], rows)

    def write_scaling(self, image_dir, work_dir):
        self.out("## Scaling")
        self.out()
        self.out("Spheres (r 0.2 m) stacked 5 mm apart in 10 layers, in an open box whose "
                 "floor grows with the count, dt 1/60 s, default presets: 10 untimed steps while "
                 "the layers close up and touch, then the mean over the timed steps in the table "
                 "(fewer for the largest piles).")
        self.out()
        for per_body, image in ((False, "bench-scaling.png"), (True, "bench-scaling-per-body.png")):
            if plots.scaling_plot(self.scaling, self.engines, work_dir,
                                  os.path.join(image_dir, image), per_body):
                self.out(f"![scaling](images/{image})")
                self.out()
        counts = sorted({p.bodies for p in self.scaling})
        rows = []
        for e in self.engines:
            mine = {p.bodies: p for p in self.scaling if p.engine == e}
            if not mine:
                continue
            rows.append([e] + [(f"{mine[c].ms_per_step:.3f} ({mine[c].ms_per_step_per_body * 1e3:.2f} us/body)"
                                if c in mine and mine[c].status == "ok"
                                else (short(mine[c].status) if c in mine else "-")) for c in counts])
        steps = {p.bodies: p.steps for p in self.scaling if p.status == "ok"}
        rows.append(["timed steps"] + [str(steps.get(c, "-")) for c in counts])
        self.table(["engine"] + [f"{c} bodies: ms/step" for c in counts], rows)
        failures = sorted({f"{p.engine}: {p.status}" for p in self.scaling if p.status != "ok"})
        if failures:
            self.out("Failed points: " + "; ".join(failures) + ".")
            self.out()
        mine = sorted((p for p in self.scaling if p.engine == "tumble"), key=lambda p: p.bodies)
        names = stage_names(mine)
        if names:
            self.out("Tumble's step by stage as the pile grows (as in *Where Tumble's step goes*, "
                     "over the timed steps only):")
            self.out()
            self.table(["bodies", "ms/step"] + [f"`{n}`" for n in names] + ["rest"],
                       [[str(p.bodies)] + stage_cells(p, names) for p in mine])

    def write_presets(self):
        self.out("## Presets")
        self.out()
        rows, seen = [], set()
        for e in self.engines:
            for (engine, _), presets in self.info.presets.items():
                if engine != e:
                    continue
                for name, description in presets:
                    if (e, name) not in seen:
                        seen.add((e, name))
                        rows.append([e, f"`{name}`", description])
        self.table(["engine", "preset", "settings"], rows)

    def write(self, docs_dir, work_dir):
        image_dir = os.path.join(docs_dir, "images")
        os.makedirs(image_dir, exist_ok=True)
        self.write_header()
        self.write_headline()
        self.write_summary()
        self.write_targets()
        self.write_needs()
        self.write_stiffness()
        self.write_stages()
        self.write_threads()
        self.out("## Scenes")
        self.out()
        for scene in self.scenes:
            self.write_scene(scene, image_dir, work_dir)
        self.write_scaling(image_dir, work_dir)
        self.write_presets()
        self.out("## Rebuilding this page")
        self.out()
        self.out("```sh\ntests/bench/report/make-report.sh          # the full run\n"
                 "tests/bench/report/make-report.sh --quick  # a smoke run: 1/60 s, defaults, short\n```")
        self.out()
        self.out("The harness alone: `tumble_bench [--engines tumble,bullet,...] [--scenes a,b] "
                 "[--dts 30,60,120,240] [--quick] [--scaling] [--no-scenes] [--csv FILE]`; it "
                 "writes FILE, FILE-scaling.csv and FILE-info.csv. Its scenes are the scene "
                 "catalogue's entries that have a meter and that peers can run (`demos/catalog/`, "
                 "docs/scenes.md#built-in-scenes): a new entry is benchmarked without a change "
                 "here. `bench_smoke [--engines a,b] [--scenes a,b]` first runs every engine, "
                 "with each of its presets, over small scenes with analytic answers "
                 "(`tests/bench/harness/common_checks.cpp`: free fall, resting bodies, free "
                 "spins, the cone's centre of mass, bounces, sliding friction) and over the checks "
                 "of what is particular to one adapter (`tests/bench/<peer>/<peer>_checks.cpp`: "
                 "shape margins, conventions, the peer's limits), each result beside its answer "
                 "and tolerance; then it runs every engine's `default` and `accurate` presets over "
                 "each of the harness's scenes for its quick duration at 1/60 s and prints the error "
                 "beside the scene's peer tolerance (`SceneEntry::peerTolerance`). `--scenes` "
                 "names scenes and checks alike; it exits 1 when any check or run is outside its "
                 "tolerance.")
        self.out()
        self.out("`tests/bench/report/test_report.py` checks that a failed, exploded, timed-out, "
                 "crashed or skipped run reaches the page as its status, never as a number or "
                 "a ratio; `make-report.sh` runs it first.")
        with open(os.path.join(docs_dir, "benchmarks.md"), "w") as f:
            f.write("\n".join(self.lines).rstrip() + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--results", required=True, help="folder holding bench*.csv")
    parser.add_argument("--build", required=True, help="the build folder (for the compiler)")
    parser.add_argument("--root", required=True, help="the repository root")
    parser.add_argument("--runtime", required=True, help="seconds the benchmarks ran")
    parser.add_argument("--args", default="", help="options given to tumble_bench")
    parser.add_argument("--docs", help="where benchmarks.md, images/ and benchmarks/*.csv go "
                                       "(default ROOT/docs)")
    a = parser.parse_args()
    runs = read_runs(os.path.join(a.results, "bench.csv"))
    scaling = read_scaling(os.path.join(a.results, "bench-scaling.csv"))
    info = read_info(os.path.join(a.results, "bench-info.csv"))
    docs = a.docs or os.path.join(a.root, "docs")
    os.makedirs(os.path.join(docs, DATA_DIR), exist_ok=True)
    for name in CSV_FILES:
        shutil.copyfile(os.path.join(a.results, name), os.path.join(docs, DATA_DIR, name))
    for name in os.listdir(os.path.join(docs, "images")) if os.path.isdir(os.path.join(docs, "images")) else []:
        if name.startswith("bench-") and name.endswith(".png"):
            os.remove(os.path.join(docs, "images", name))
    facts = machine(a.build, a.root)
    try:
        with open(os.path.join(a.results, "load-before.txt")) as f:
            facts["load"] = f.read().strip()
    except OSError:
        facts["load"] = "unknown"
    Report(runs, scaling, info, facts, a.runtime, a.args.strip()).write(docs, a.results)


if __name__ == "__main__":
    main()
