"""Generate ``glemu/_enums.py`` from the Khronos registry (``gl.xml``, as shipped by glad2).

Every enum that the desktop GL features 1.0 ... 4.6 require (compatibility profile, nothing removed)
is emitted, plus the tokens of the extensions glemu implements (WIN_phong_shading).  Hand-typed
enum values drift; these are read from the registry, so they cannot.

Run:  python tools/gen_enums.py            (needs ``pip install glad2``)
"""
from __future__ import annotations

import argparse
import os
import xml.etree.ElementTree as ET
from pathlib import Path

EXTENSIONS = ("GL_WIN_phong_shading",)


def registry_path() -> Path:
    import glad  # type: ignore[import-not-found]

    return Path(os.path.dirname(glad.__file__)) / "files" / "gl.xml"


def read_registry(path: Path) -> tuple[dict[str, int], list[str]]:
    root = ET.parse(path).getroot()
    values: dict[str, int] = {}
    for enums in root.findall("enums"):
        for e in enums.findall("enum"):
            if e.get("api") not in (None, "gl"):
                continue
            values[e.get("name")] = int(e.get("value"), 0)
    wanted: list[str] = []
    seen: set[str] = set()

    def want(name: str) -> None:
        if name not in seen and name in values:
            seen.add(name)
            wanted.append(name)

    for feature in root.findall("feature"):
        if feature.get("api") != "gl":
            continue
        for req in feature.findall("require"):
            for e in req.findall("enum"):
                want(e.get("name"))
    for ext in root.findall("extensions/extension"):
        if ext.get("name") in EXTENSIONS:
            for e in ext.findall("require/enum"):
                want(e.get("name"))
    return values, wanted


def read_commands(path: Path, max_version: float = 2.1) -> list[str]:
    """The desktop GL commands of versions 1.0 ... ``max_version`` (compatibility profile)."""
    root = ET.parse(path).getroot()
    names: list[str] = []
    for feature in root.findall("feature"):
        if feature.get("api") != "gl" or float(feature.get("number")) > max_version:
            continue
        for req in feature.findall("require"):
            for c in req.findall("command"):
                if c.get("name") not in names:
                    names.append(c.get("name"))
    return names


def render_commands(names: list[str]) -> str:
    body = ",\n".join(f"    {n!r}" for n in names)
    return (
        "# GENERATED FILE - do not edit.  Made by tools/gen_enums.py from the Khronos gl.xml registry.\n"
        '"""The names of every OpenGL 1.0 - 2.1 command (compatibility profile)."""\n\n'
        f"GL_COMMANDS = (\n{body},\n)\n"
    )


def all_registry_values(path: Path) -> set[int]:
    """Every value the registry assigns to any enum of any API (for collision checks)."""
    root = ET.parse(path).getroot()
    out = set()
    for enums in root.findall("enums"):
        for e in enums.findall("enum"):
            try:
                out.add(int(e.get("value"), 0))
            except (TypeError, ValueError):
                pass
    return out


def render(values: dict[str, int], wanted: list[str]) -> str:
    lines = [
        "# GENERATED FILE - do not edit.  Made by tools/gen_enums.py from the Khronos gl.xml registry.",
        '"""OpenGL enum values, generated from the Khronos registry."""',
        "from glemu._constant import Constant as _C",
        "",
    ]
    for name in wanted:
        v = values[name]
        if v < 0:
            v &= 0xFFFFFFFFFFFFFFFF if v < -(2**32) else 0xFFFFFFFF
        lines.append(f"{name} = _C({name!r}, 0x{v:X})")
    lines.append("")
    lines.append("__all__ = [" + ", ".join(repr(n) for n in wanted) + "]")
    lines.append("")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=str(Path(__file__).parent.parent / "glemu" / "_enums.py"))
    args = ap.parse_args()
    values, wanted = read_registry(registry_path())
    Path(args.out).write_text(render(values, wanted))
    print(f"wrote {len(wanted)} enums to {args.out}")
    commands = read_commands(registry_path())
    out = Path(args.out).with_name("_commands.py")
    out.write_text(render_commands(commands))
    print(f"wrote {len(commands)} command names to {out}")


if __name__ == "__main__":
    main()
