"""Reads tumble_bench's CSV files and the facts about the machine the report quotes."""

import csv
import math
import os
import platform
import re
import subprocess
from dataclasses import dataclass, field


@dataclass
class Run:
    engine: str
    scene: str
    preset: str
    dt: float
    steps: int
    status: str
    wall_s: float
    cost: float  # wall seconds per simulated second
    ms_per_step: float
    error_name: str
    error_unit: str
    error: float
    figures: dict = field(default_factory=dict)
    stages: dict = field(default_factory=dict)  # stage -> mean ms per step, in the step's order

    @property
    def ok(self):
        return self.status == "ok" and math.isfinite(self.error)

    @property
    def rate(self):
        return round(1.0 / self.dt)


@dataclass
class ScalingPoint:
    engine: str
    bodies: int
    steps: int
    ms_per_step: float
    ms_per_step_per_body: float
    status: str
    stages: dict = field(default_factory=dict)


@dataclass
class Info:
    versions: dict = field(default_factory=dict)       # engine -> version
    presets: dict = field(default_factory=dict)        # (engine, scene) -> [(name, description)]
    substitutions: dict = field(default_factory=dict)  # (engine, scene) -> text
    needs: dict = field(default_factory=dict)          # scene -> {feature: bool}
    scenes: dict = field(default_factory=dict)         # scene -> {answer, bodies, ...}


def _figures(text):
    out = {}
    for item in filter(None, text.split(";")):
        name, _, value = item.partition("=")
        out[name] = float(value)
    return out


STAGE_PREFIX, STAGE_SUFFIX = "stage_", "_ms"


def _stages(row):
    """The row's stage_<name>_ms columns, in the CSV's (the step's) order; an engine that does
    not time its stages leaves them blank."""
    return {k[len(STAGE_PREFIX):-len(STAGE_SUFFIX)]: float(v) for k, v in row.items()
            if k.startswith(STAGE_PREFIX) and k.endswith(STAGE_SUFFIX) and v}


def read_runs(path):
    with open(path, newline="") as f:
        return [Run(r["engine"], r["scene"], r["preset"], float(r["dt"]), int(r["steps"]),
                    r["status"], float(r["wall_s"]), float(r["wall_s_per_sim_s"]),
                    float(r["ms_per_step"]), r["error_name"], r["error_unit"], float(r["error"]),
                    _figures(r["figures"]), _stages(r))
                for r in csv.DictReader(f)]


def read_scaling(path):
    with open(path, newline="") as f:
        return [ScalingPoint(r["engine"], int(r["bodies"]), int(r["steps"]), float(r["ms_per_step"]),
                             float(r["ms_per_step_per_body"]), r["status"], _stages(r))
                for r in csv.DictReader(f)]


def read_info(path):
    info = Info()
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            kind, engine, scene, name, value = (r["record"], r["engine"], r["scene"], r["name"],
                                                r["value"])
            if kind == "version":
                info.versions[engine] = value
            elif kind == "preset":
                info.presets.setdefault((engine, scene), []).append((name, value))
            elif kind == "substitution":
                info.substitutions[(engine, scene)] = value
            elif kind == "needs":
                info.needs.setdefault(scene, {})[name] = value == "1"
            elif kind == "scene":
                info.scenes.setdefault(scene, {})[name] = value
    return info


def _run(command):
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return ""


def machine(build_dir, root):
    """CPU, cores, memory, OS, compiler, commit and date, each as a short string."""
    facts = {}
    cpu = re.search(r"Model name:\s*(.+)", _run(["lscpu"]))
    facts["cpu"] = cpu.group(1).strip() if cpu else platform.processor() or "unknown"
    facts["cores"] = str(os.cpu_count())
    try:
        with open("/proc/meminfo") as f:
            kib = int(re.search(r"MemTotal:\s*(\d+)", f.read()).group(1))
        facts["memory"] = f"{kib / 1024 / 1024:.1f} GiB"
    except (OSError, AttributeError):
        facts["memory"] = "unknown"
    try:
        with open("/etc/os-release") as f:
            facts["os"] = re.search(r'PRETTY_NAME="(.+)"', f.read()).group(1)
    except (OSError, AttributeError):
        facts["os"] = platform.platform()
    compiler = "c++"
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
            found = re.search(r"CMAKE_CXX_COMPILER:\w+=(.+)", f.read())
            compiler = found.group(1).strip() if found else compiler
    except OSError:
        pass
    facts["compiler"] = (_run([compiler, "--version"]).splitlines() or ["unknown"])[0]
    commit = _run(["git", "-C", root, "rev-parse", "--short", "HEAD"]).strip() or "unknown"
    # The report's own outputs, rewritten by this very run, do not make the code it measured dirty.
    dirty = _run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no", "--", ".",
                  ":!docs/benchmarks.md", ":!docs/images", ":!docs/benchmarks"]).strip()
    facts["commit"] = commit + (" with uncommitted changes" if dirty else "")
    facts["date"] = _run(["date", "-u", "+%Y-%m-%d %H:%M UTC"]).strip()
    return facts
