"""The ``glemu`` command line (also ``python -m glemu``).

Subcommands are registered by functions ``add_<name>_parser(subparsers) -> None`` that create
their parser and bind a handler with ``parser.set_defaults(func=handler)``, where
``handler(args: argparse.Namespace) -> int`` returns the exit status.

Built in: ``compare`` and ``info``. Optional subcommands live in other modules and are
registered when those modules exist (see :data:`OPTIONAL_SUBCOMMANDS`); e.g. ``glemu run``
comes from ``add_run_parser`` in ``glemu/runner/cli_run.py``. Keep such modules cheap to
import: they are imported on every invocation to build the parser.
"""
from __future__ import annotations

import argparse
import importlib
import json
import math
import sys
from collections.abc import Sequence
from typing import Any, Callable

__all__ = ["OPTIONAL_SUBCOMMANDS", "add_compare_parser", "add_info_parser", "build_parser", "main"]

SubparserAdder = Callable[[Any], None]  # takes argparse's _SubParsersAction

#: (module, function) pairs registered when the module can be imported.
OPTIONAL_SUBCOMMANDS: tuple[tuple[str, str], ...] = (("glemu.runner.cli_run", "add_run_parser"),)


def _err(command: str, message: str) -> None:
    print(f"glemu {command}: error: {message}", file=sys.stderr)


# --------------------------------------------------------------------------- compare

def _int_0_255(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
    if not 0 <= value <= 255:
        raise argparse.ArgumentTypeError(f"must be within 0..255, got {value}")
    return value


def _fraction(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be within 0..1, got {value}")
    return value


def _db(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if math.isnan(value):
        raise argparse.ArgumentTypeError("must be a number, got nan")
    return value


def add_compare_parser(subparsers: Any) -> None:
    """Register ``glemu compare A B [--diff D] [--max-diff N] [--max-fraction F] [--min-psnr DB]``."""
    p = subparsers.add_parser(
        "compare",
        help="compare two images and print the figures",
        description="Compare image A (actual) with image B (expected). Exit status: 0 within "
                    "tolerance, 1 out of tolerance, 2 bad input (missing or unreadable file, "
                    "different sizes).",
    )
    p.add_argument("actual", metavar="A", help="the image to check (e.g. a rendered frame)")
    p.add_argument("expected", metavar="B", help="the reference image")
    p.add_argument("--diff", metavar="D", help="write a heat-map PNG of the differences to D")
    p.add_argument("--max-diff", type=_int_0_255, default=1, metavar="N",
                   help="a pixel differs when a channel is off by more than N (default 1)")
    p.add_argument("--max-fraction", type=_fraction, default=0.0, metavar="F",
                   help="fraction of pixels allowed to differ, 0..1 (default 0)")
    p.add_argument("--min-psnr", type=_db, default=None, metavar="DB",
                   help="also require a PSNR of at least DB decibels")
    p.set_defaults(func=_cmd_compare)


def _cmd_compare(args: argparse.Namespace) -> int:
    from glemu.testing.compare import (
        ImageError,
        SizeMismatchError,
        Tolerance,
        compare_images,
        diff_heatmap,
        load_image,
        save_png,
    )

    tol = Tolerance(args.max_diff, args.max_fraction, args.min_psnr)
    try:
        actual = load_image(args.actual)
        expected = load_image(args.expected)
        result = compare_images(actual, expected, threshold=tol.max_diff)
    except SizeMismatchError as exc:
        _err("compare", f"images differ in size: {args.actual} is {exc.actual_size[0]}x"
                        f"{exc.actual_size[1]}, {args.expected} is {exc.expected_size[0]}x"
                        f"{exc.expected_size[1]}")
        return 2
    except ImageError as exc:
        _err("compare", str(exc))
        return 2
    print(result.summary())
    if args.diff:
        try:
            path = save_png(diff_heatmap(result, expected), args.diff)
        except OSError as exc:
            _err("compare", f"cannot write {args.diff}: {exc}")
            return 2
        print(f"{'diff image:':18} {path}")
    problems = tol.failures(result)
    if problems:
        print("FAIL: " + "; ".join(problems))
        return 1
    print(f"OK: within tolerance ({tol.describe()})")
    return 0


# --------------------------------------------------------------------------- info

def add_info_parser(subparsers: Any) -> None:
    """Register ``glemu info [--json]``."""
    p = subparsers.add_parser(
        "info",
        help="show the GL backend in use and what was tried",
        description="Show the backend glemu picks, its GL renderer and version, and every "
                    "backend tried. Exit status 1 when no backend is usable.",
    )
    p.add_argument("--json", action="store_true", help="print the raw description as JSON")
    p.set_defaults(func=_cmd_info)


def _format_info(info: dict) -> str:
    from glemu import __version__

    lines = [
        f"glemu:    {__version__}",
        f"backend:  {info.get('backend') or '(none usable)'}",
        f"renderer: {info.get('renderer') or '-'}",
        f"version:  {info.get('version') or '-'}",
        "tried:",
    ]
    tried = info.get("tried") or []
    for name, error in tried:
        lines.append(f"  {name}: {'ok' if error is None else f'failed: {error}'}")
    if not tried:
        lines.append("  (nothing)")
    return "\n".join(lines)


def _cmd_info(args: argparse.Namespace) -> int:
    try:
        from glemu import backends  # imported lazily: it may load GL libraries
    except ImportError as exc:
        _err("info", f"glemu.backends is not available: {exc}")
        return 1
    try:
        info = backends.describe()
    except Exception as exc:  # noqa: BLE001 - a broken GL stack is reported, not a traceback
        _err("info", f"describing the GL backend failed: {type(exc).__name__}: {exc}")
        return 1
    if args.json:
        print(json.dumps(info, indent=2, default=str))
    else:
        print(_format_info(info))
    return 0 if info.get("backend") else 1


# --------------------------------------------------------------------------- parser / main

BUILTIN_SUBCOMMANDS: tuple[SubparserAdder, ...] = (add_compare_parser, add_info_parser)


def _optional_adders() -> list[SubparserAdder]:
    adders = []
    for module_name, function_name in OPTIONAL_SUBCOMMANDS:
        try:
            module = importlib.import_module(module_name)
            adders.append(getattr(module, function_name))
        except ModuleNotFoundError as exc:
            missing = exc.name or ""
            if missing and (module_name == missing or module_name.startswith(missing + ".")):
                continue  # not written yet / not installed: no such subcommand
            print(f"glemu: warning: {module_name} could not be loaded: {exc}", file=sys.stderr)
        except Exception as exc:  # noqa: BLE001 - keep the other subcommands usable
            print(f"glemu: warning: {module_name} could not be loaded: "
                  f"{type(exc).__name__}: {exc}", file=sys.stderr)
    return adders


def build_parser() -> argparse.ArgumentParser:
    """The ``glemu`` argument parser with every available subcommand registered."""
    from glemu import __version__

    parser = argparse.ArgumentParser(
        prog="glemu", description="glemu: OpenGL 1.x fixed-function pipeline on GLSL shaders."
    )
    parser.add_argument("--version", action="version", version=f"glemu {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for add in (*BUILTIN_SUBCOMMANDS, *_optional_adders()):
        add(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status (argparse errors give 2)."""
    parser = build_parser()
    try:
        args = parser.parse_args(None if argv is None else list(argv))
    except SystemExit as exc:  # --help, --version, usage errors
        return exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    func = getattr(args, "func", None)
    if func is None:
        parser.print_help(sys.stderr)
        return 2
    return int(func(args))


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
