"""Image comparison figures, artifacts, and the ``glemu compare`` / ``glemu info`` CLI."""
from __future__ import annotations

import math
import os
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from glemu import cli
from glemu.testing.compare import (
    ImageError,
    ImageLoadError,
    ImageMismatch,
    SizeMismatchError,
    Tolerance,
    assert_image_matches,
    compare_images,
    diff_heatmap,
    load_image,
    resolve_artifacts_dir,
    safe_name,
    save_png,
)

REPO_ROOT = Path(__file__).resolve().parents[1]
H, W = 16, 24


def make_image(channels: int = 4, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = rng.integers(60, 200, size=(H, W, channels), dtype=np.uint8)
    if channels == 4:
        img[..., 3] = 255
    return img


def off_by(img: np.ndarray, amount: int, y: int = 3, x: int = 5, c: int = 1) -> np.ndarray:
    out = img.copy()
    out[y, x, c] = int(out[y, x, c]) + amount
    return out


# --------------------------------------------------------------------------- figures

def test_identical_images() -> None:
    img = make_image()
    r = compare_images(img, img.copy())
    assert (r.max_diff, r.diff_pixels, r.diff_fraction, r.mean_abs_diff) == (0, 0, 0.0, 0.0)
    assert math.isinf(r.psnr) and r.psnr > 0
    assert r.identical and (r.width, r.height, r.channels) == (W, H, 4)


@pytest.mark.parametrize("amount", [1, 50])
def test_one_pixel_off(amount: int) -> None:
    img = make_image()
    r = compare_images(off_by(img, amount), img)
    n_values = H * W * 4
    assert r.max_diff == amount
    assert r.diff_pixels == 1 and r.diff_fraction == pytest.approx(1 / (H * W))
    assert r.mean_abs_diff == pytest.approx(amount / n_values)
    mse = amount**2 / n_values
    assert r.psnr == pytest.approx(10 * math.log10(255**2 / mse))
    assert r.pixels_over(amount) == 0 and r.pixels_over(amount - 1) == 1


def test_threshold_counts_only_pixels_above_it() -> None:
    img = make_image()
    other = off_by(off_by(img, 1, y=0, x=0), 50, y=1, x=1)
    r = compare_images(other, img, threshold=1)
    assert r.threshold == 1 and r.diff_pixels == 1 and r.max_diff == 50


def test_psnr_matches_formula_on_noisy_image() -> None:
    img = make_image()
    noisy = np.clip(img.astype(int) + np.random.default_rng(7).integers(-9, 10, img.shape), 0,
                    255).astype(np.uint8)
    r = compare_images(noisy, img)
    mse = np.mean((noisy.astype(float) - img.astype(float)) ** 2)
    assert r.psnr == pytest.approx(10 * math.log10(255.0**2 / mse))
    assert r.mean_abs_diff == pytest.approx(np.mean(np.abs(noisy.astype(float) - img)))


def test_rgb_vs_rgba_compares_rgb_only() -> None:
    rgba = make_image(4)
    rgba[..., 3] = 0  # alpha is ignored when the other image has none
    rgb = rgba[..., :3].copy()
    r = compare_images(rgba, rgb)
    assert r.channels == 3 and r.identical


def test_rgba_vs_rgba_compares_alpha() -> None:
    img = make_image(4)
    other = off_by(img, -7, c=3)
    r = compare_images(other, img)
    assert r.channels == 4 and r.max_diff == 7


def test_size_mismatch_is_a_clear_error() -> None:
    with pytest.raises(SizeMismatchError, match=r"actual is 24x16, expected is 24x8"):
        compare_images(make_image(), make_image()[:8])


def test_inputs_from_pil_and_paths(tmp_path: Path) -> None:
    img = make_image(4)
    path = save_png(img, tmp_path / "sub" / "img.png")
    assert np.array_equal(load_image(path), img)
    assert np.array_equal(load_image(str(path)), img)
    assert np.array_equal(load_image(Image.fromarray(img[..., :3])), img[..., :3])
    grey = load_image(Image.fromarray(img[..., 0]))  # mode "L" becomes RGB
    assert grey.shape == (H, W, 3)
    assert compare_images(path, Image.fromarray(img)).identical


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros((4, 4, 4), np.float32), "uint8"),
        (np.zeros((4, 4), np.uint8), r"\(H, W, 3\)"),
        (np.zeros((4, 4, 2), np.uint8), r"\(H, W, 3\)"),
        (np.zeros((0, 4, 4), np.uint8), "empty"),
    ],
)
def test_bad_arrays_rejected(bad: np.ndarray, message: str) -> None:
    with pytest.raises(ImageError, match=message):
        load_image(bad)


def test_missing_and_unreadable_files(tmp_path: Path) -> None:
    with pytest.raises(ImageLoadError, match="no such file"):
        load_image(tmp_path / "nope.png")
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not a png")
    with pytest.raises(ImageLoadError, match="not a readable image"):
        load_image(junk)
    with pytest.raises(TypeError):
        load_image(42)  # type: ignore[arg-type]


def test_tolerance_validation_and_failures() -> None:
    with pytest.raises(ValueError):
        Tolerance(max_diff=256)
    with pytest.raises(ValueError):
        Tolerance(max_fraction=1.5)
    img = make_image()
    r = compare_images(off_by(img, 50), img)
    assert Tolerance(max_diff=50).failures(r) == []
    assert Tolerance(max_fraction=0.01).failures(r) == []
    assert len(Tolerance().failures(r)) == 1
    assert Tolerance(max_diff=50, min_psnr=99).failures(r)[0].startswith("PSNR")


def test_heatmap_marks_differences() -> None:
    img = make_image()
    other = off_by(off_by(img, 1, y=0, x=0), 50, y=1, x=1)
    heat = diff_heatmap(compare_images(other, img), background=img)
    assert heat.shape == (H, W, 3) and heat.dtype == np.uint8
    assert tuple(heat[1, 1]) == (255, 255, 255)  # largest difference: white
    assert heat[0, 0, 0] == 255 and heat[0, 0, 2] == 0  # smallest: red-ish, clearly visible
    assert heat[5, 5].max() < 64  # unchanged: dim grey background


# --------------------------------------------------------------------------- assert_image_matches

def test_assert_passes_within_tolerance(tmp_path: Path) -> None:
    img = make_image()
    r = assert_image_matches(off_by(img, 1), img, artifacts_dir=tmp_path)
    assert r.max_diff == 1
    assert_image_matches(off_by(img, 50), img, max_diff=50, artifacts_dir=tmp_path)
    assert_image_matches(off_by(img, 50), img, max_fraction=0.01, min_psnr=30,
                         artifacts_dir=tmp_path)
    assert list(tmp_path.iterdir()) == []  # nothing written on success


def test_assert_failure_message_and_artifacts(tmp_path: Path) -> None:
    img = make_image()
    baseline = save_png(img, tmp_path / "base" / "triangle.png")
    art = tmp_path / "art"
    with pytest.raises(ImageMismatch) as info:
        assert_image_matches(off_by(img, 50), baseline, artifacts_dir=art)
    err = info.value
    msg = str(err)
    assert isinstance(err, AssertionError)
    assert "'triangle'" in msg and str(baseline) in msg
    assert "max channel diff:  50" in msg and "1 of 384" in msg and "dB" in msg
    assert set(err.artifacts) == {"expected", "actual", "diff"}
    for kind, path in err.artifacts.items():
        assert path == art / f"triangle-{kind}.png" and path.is_file()
        assert str(path) in msg
    assert np.array_equal(load_image(err.artifacts["actual"]), off_by(img, 50))
    diff = load_image(err.artifacts["diff"])
    assert diff.shape == (H, W, 3) and tuple(diff[3, 5]) == (255, 255, 255)
    assert err.result is not None and err.result.max_diff == 50


def test_assert_min_psnr(tmp_path: Path) -> None:
    img = make_image()
    with pytest.raises(ImageMismatch, match="below min_psnr=60"):
        assert_image_matches(off_by(img, 50), img, max_diff=255, min_psnr=60,
                             artifacts_dir=tmp_path, name="psnr")


def test_assert_size_mismatch_fails_with_artifacts(tmp_path: Path) -> None:
    with pytest.raises(ImageMismatch, match="differ in size") as info:
        assert_image_matches(make_image(), make_image()[:8], artifacts_dir=tmp_path, name="s")
    assert set(info.value.artifacts) == {"expected", "actual"}
    assert all(p.is_file() for p in info.value.artifacts.values())


def test_artifacts_dir_resolution(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("GLEMU_ARTIFACTS", raising=False)
    assert resolve_artifacts_dir() == tmp_path / "glemu-artifacts"
    monkeypatch.setenv("GLEMU_ARTIFACTS", str(tmp_path / "from-env"))
    assert resolve_artifacts_dir() == tmp_path / "from-env"
    assert resolve_artifacts_dir("explicit") == tmp_path / "explicit"
    img = make_image()
    with pytest.raises(ImageMismatch):
        assert_image_matches(off_by(img, 9), img, name="envcase")
    assert (tmp_path / "from-env" / "envcase-diff.png").is_file()


def test_safe_name() -> None:
    assert safe_name("tests/test_a.py::test_b[x-1]") == "tests_test_a.py_test_b_x-1"
    long = safe_name("a" * 500)
    assert len(long) <= 120 and long != safe_name("a" * 501)


# --------------------------------------------------------------------------- CLI

@pytest.fixture
def pngs(tmp_path: Path) -> dict:
    img = make_image()
    paths = {
        "a": save_png(img, tmp_path / "a.png"),
        "a2": save_png(img.copy(), tmp_path / "a2.png"),
        "off1": save_png(off_by(img, 1), tmp_path / "off1.png"),
        "off50": save_png(off_by(img, 50), tmp_path / "off50.png"),
        "small": save_png(img[:8], tmp_path / "small.png"),
        "junk": tmp_path / "junk.png",
        "missing": tmp_path / "missing.png",
    }
    paths["junk"].write_bytes(b"garbage")
    return {k: str(v) for k, v in paths.items()}


def test_cli_compare_identical(pngs: dict, capsys: pytest.CaptureFixture) -> None:
    assert cli.main(["compare", pngs["a"], pngs["a2"]]) == 0
    out = capsys.readouterr().out
    assert "PSNR:" in out and "inf" in out and out.rstrip().splitlines()[-1].startswith("OK")


def test_cli_compare_within_default_tolerance(pngs: dict, capsys: pytest.CaptureFixture) -> None:
    assert cli.main(["compare", pngs["off1"], pngs["a"]]) == 0
    assert "max channel diff:  1" in capsys.readouterr().out


def test_cli_compare_out_of_tolerance(pngs: dict, tmp_path: Path,
                                      capsys: pytest.CaptureFixture) -> None:
    diff = tmp_path / "out" / "d.png"
    assert cli.main(["compare", pngs["off50"], pngs["a"], "--diff", str(diff)]) == 1
    out = capsys.readouterr().out
    assert "max channel diff:  50" in out and "FAIL:" in out and str(diff) in out
    assert load_image(diff).shape == (H, W, 3)
    assert cli.main(["compare", pngs["off50"], pngs["a"], "--max-diff", "50"]) == 0
    assert cli.main(["compare", pngs["off50"], pngs["a"], "--max-fraction", "0.01"]) == 0
    assert cli.main(["compare", pngs["off50"], pngs["a"], "--max-diff", "50",
                     "--min-psnr", "60"]) == 1


@pytest.mark.parametrize(
    "args, message",
    [
        (["missing", "a"], "missing.png: no such file"),
        (["a", "junk"], "junk.png: not a readable image"),
        (["a", "small"], "images differ in size: .*a.png is 24x16, .*small.png is 24x8"),
    ],
)
def test_cli_compare_bad_input(pngs: dict, args: list, message: str,
                               capsys: pytest.CaptureFixture) -> None:
    assert cli.main(["compare", *(pngs[a] for a in args)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("glemu compare: error:")
    assert __import__("re").search(message, captured.err)


def test_cli_usage_errors(pngs: dict, capsys: pytest.CaptureFixture) -> None:
    assert cli.main(["compare", pngs["a"], pngs["a"], "--max-diff", "300"]) == 2
    assert "0..255" in capsys.readouterr().err
    assert cli.main(["compare", pngs["a"]]) == 2
    assert cli.main([]) == 2
    assert cli.main(["--version"]) == 0


def test_cli_info(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture) -> None:
    fake = types.ModuleType("glemu.backends")
    fake.describe = lambda: {  # type: ignore[attr-defined]
        "backend": "egl", "renderer": "llvmpipe (LLVM 15.0.7, 256 bits)", "version": "3.3 Mesa",
        "tried": [("egl", None), ("osmesa", "libOSMesa.so: not found")],
    }
    import glemu
    monkeypatch.setitem(sys.modules, "glemu.backends", fake)
    monkeypatch.setattr(glemu, "backends", fake, raising=False)
    assert cli.main(["info"]) == 0
    out = capsys.readouterr().out
    assert "backend:  egl" in out and "llvmpipe" in out and "3.3 Mesa" in out
    assert "egl: ok" in out and "osmesa: failed: libOSMesa.so: not found" in out
    assert cli.main(["info", "--json"]) == 0
    assert '"renderer": "llvmpipe' in capsys.readouterr().out


def test_cli_info_without_backends(monkeypatch: pytest.MonkeyPatch,
                                   capsys: pytest.CaptureFixture) -> None:
    import glemu
    monkeypatch.setitem(sys.modules, "glemu.backends", None)  # import raises ImportError
    monkeypatch.delattr(glemu, "backends", raising=False)
    assert cli.main(["info"]) == 1
    assert "glemu info: error: glemu.backends is not available" in capsys.readouterr().err


def test_cli_registers_optional_run_subcommand(monkeypatch: pytest.MonkeyPatch) -> None:
    calls = []

    def add_run_parser(subparsers) -> None:
        p = subparsers.add_parser("run", help="run a legacy script")
        p.add_argument("script")
        p.set_defaults(func=lambda args: calls.append(args.script) or 0)

    fake = types.ModuleType("glemu.runner.cli_run")
    fake.add_run_parser = add_run_parser  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "glemu.runner.cli_run", fake)
    assert cli.main(["run", "demo.py"]) == 0
    assert calls == ["demo.py"]


def test_cli_broken_optional_module_does_not_break_compare(
    pngs: dict, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    fake = types.ModuleType("glemu.runner.cli_run")  # no add_run_parser: AttributeError
    monkeypatch.setitem(sys.modules, "glemu.runner.cli_run", fake)
    assert cli.main(["compare", pngs["a"], pngs["a2"]]) == 0
    assert "warning: glemu.runner.cli_run could not be loaded" in capsys.readouterr().err


def test_python_dash_m_glemu(pngs: dict) -> None:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(REPO_ROOT), *filter(None, [os.environ.get("PYTHONPATH")])]))
    runs = {
        args: subprocess.run([sys.executable, "-m", "glemu", "compare", *(pngs[a] for a in args)],
                             capture_output=True, text=True, env=env, timeout=60, check=False)
        for args in [("a", "a2"), ("off50", "a"), ("a", "missing")]
    }
    assert [p.returncode for p in runs.values()] == [0, 1, 2]
    assert "OK" in runs[("a", "a2")].stdout
    assert "FAIL" in runs[("off50", "a")].stdout
    assert "no such file" in runs[("a", "missing")].stderr
