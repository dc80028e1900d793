"""The benchmark suite runs: every workload, a few frames, small sizes (no timing assertions -
the figures depend on the machine; this keeps the suite from rotting)."""
from __future__ import annotations

import json

import pytest

from benchmarks import harness, run
from benchmarks.workloads import WORKLOADS, Params

SMALL = Params(scale=0.02, size=48, soak_frames=60, soak_check_at=20)


@pytest.fixture(scope="module")
def results():
    out = {}
    for w in WORKLOADS:
        res = harness.run_workload(w, SMALL, harness.QUICK)
        run.add_ratios(res)
        out[w.name] = res
    return out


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


def test_glemu_draws_what_mesa_draws(results):
    """The scenes draw the same thing on both (a sanity check that the workloads are real)."""
    res = results["display_list"]
    assert res["impls"]["glemu"]["per_frame"]["draw_calls"] == 2  # 20 * 0.02 -> 2 calls
    assert res["glemu_vs_mesa"] > 0 and res["glemu_vs_plain"] > 0


def test_state_churn_compiles_only_in_the_first_frame(results):
    # (the first frame may compile nothing: programs are shared by the glemu contexts of one
    # GL context, and an earlier workload may have built them)
    g = results["state_churn"]["impls"]["glemu"]
    assert g["first_frame_counters"]["uniform_uploads"] >= 1
    assert g["per_frame"]["compilations"] == 0


def test_soak_reports_memory_and_objects(results):
    s = results["soak"]["impls"]["glemu"]
    assert s["frames"] == SMALL.soak_frames
    assert s["gpu_objects_at_check"]["Program"] >= 1
    assert s["gpu_objects_end"] == s["gpu_objects_at_check"]


def test_targets_table_and_json(results, tmp_path, capsys):
    tlist = run.targets(results)
    names = {t["workload"] for t in tlist}
    assert {"immediate", "display_list", "vertex_arrays", "state_churn", "fill_phong", "soak",
            "per_draw", "per_draw_matrix", "lights8_phong"} <= names
    run.print_table(list(results.values()))
    run.print_targets(tlist)
    out = capsys.readouterr().out
    assert "per_draw" in out and "targets" in out
    path = tmp_path / "r.json"
    path.write_text(json.dumps({"workloads": list(results.values()), "targets": tlist},
                               default=str))
    assert json.loads(path.read_text())["targets"]


def test_command_line_quick(tmp_path, capsys):
    path = tmp_path / "out.json"
    assert run.main(["--quick", "--scale", "0.01", "--size", "32", "--soak-frames", "30",
                     "--json", str(path), "per_draw", "soak"]) == 0
    doc = json.loads(path.read_text())
    assert [w["name"] for w in doc["workloads"]] == ["per_draw", "soak"]
    assert "glemu" in doc["workloads"][0]["impls"]
