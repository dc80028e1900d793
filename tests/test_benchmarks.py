"""The benchmark suite runs: every workload, a few frames, small sizes (no timing assertions -
the figures depend on the machine; this keeps the suite from rotting).

The suite runs as its command, ``python -m benchmarks.run --quick``, in a subprocess: it makes
and destroys many GL contexts (Mesa through PyOpenGL, glemu, plain moderngl), which is its own
business and no other test's.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from benchmarks import run
from benchmarks.workloads import WORKLOADS

ROOT = Path(__file__).resolve().parent.parent
SOAK_FRAMES = 60


@pytest.fixture(scope="module")
def doc(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "results.json"
    proc = subprocess.run(
        [sys.executable, "-m", "benchmarks.run", "--quick", "--scale", "0.02", "--size", "48",
         "--soak-frames", str(SOAK_FRAMES), "--json", str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=240, check=False,
        env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.returncode == 0, proc.stderr[-3000:]
    data = json.loads(out.read_text())
    data["stdout"] = proc.stdout
    return data


@pytest.fixture(scope="module")
def results(doc):
    return {w["name"]: w for w in doc["workloads"]}


@pytest.mark.parametrize("name", [w.name for w in WORKLOADS])
def test_workload_runs_on_each_implementation(results, name):
    res = results[name]
    w = next(w for w in WORKLOADS if w.name == name)
    if "glemu" in res["skipped"]:
        # only a command glemu does not emulate yet may skip a workload
        assert res["skipped"]["glemu"].startswith("not emulated yet"), res["skipped"]
        return
    expected = {"glemu"} | ({"mesa"} if w.mesa and name != "soak" else set()) | (
        {"plain"} if w.plain else set()) | ({"ref"} if w.reference else set())
    assert set(res["impls"]) == expected
    for impl, e in res["impls"].items():
        assert e["median_s"] > 0.0, impl
        assert e["frames"] >= 1, impl
    g = res["impls"]["glemu"]
    assert g["per_frame"]["draw_calls"] >= 1  # the frame really drew through the renderer


def test_glemu_draws_what_the_scene_asks(results):
    res = results["display_list"]
    assert res["impls"]["glemu"]["per_frame"]["draw_calls"] == 2  # 20 * 0.02 -> 2 calls
    assert res["glemu_vs_mesa"] > 0 and res["glemu_vs_plain"] > 0
    # glMaterial between the small draws joins them, and so does a matrix change (the batch
    # carries a matrix palette; 20 draws at scale 0.02 fit one palette)
    assert results["per_draw"]["impls"]["glemu"]["per_frame"]["draw_calls"] == 1
    assert results["per_draw_matrix"]["impls"]["glemu"]["per_frame"]["draw_calls"] == 1
    # small display lists join the batch as well (Context.join_geometry)
    assert results["per_draw_lists"]["impls"]["glemu"]["per_frame"]["draw_calls"] == 1


def test_state_churn_compiles_only_in_the_first_frame(results):
    g = results["state_churn"]["impls"]["glemu"]
    assert g["first_frame_counters"]["uniform_uploads"] >= 1
    assert g["per_frame"]["compilations"] == 0


def test_soak_reports_memory_and_objects(results):
    s = results["soak"]["impls"]["glemu"]
    assert s["frames"] == SOAK_FRAMES
    assert s["gpu_objects_at_check"]["Program"] >= 1
    assert s["gpu_objects_end"] == s["gpu_objects_at_check"]


def test_targets_table_and_json(doc, results, capsys):
    names = {t["workload"] for t in doc["targets"]}
    assert {"immediate", "display_list", "vertex_arrays", "state_churn", "fill_phong", "soak",
            "per_draw", "per_draw_matrix", "per_draw_lists", "lights8_phong"} <= names
    assert "targets (ratios from this run)" in doc["stdout"]
    assert doc["targets"] == json.loads(json.dumps(run.targets(results), default=str))
    run.print_table(list(results.values()))
    assert "per_draw_matrix" in capsys.readouterr().out
