"""Generate ``glemu/_enums.py`` from the Khronos registry (``gl.xml``, as shipped by glad2).

Every enum that the desktop GL features 1.0 ... 4.6 require (compatibility profile, nothing removed)
is emitted, plus the tokens of the extensions glemu implements (WIN_phong_shading).  Hand-typed
enum values drift; these are read from the registry, so they cannot.

It also writes ``glemu/_commands.py`` (the names of the GL 1.0 - 2.1 commands) and
``glemu/_registry.py``: for every desktop GL version and every extension the registry lists for
desktop GL, the tokens and commands it requires, the values of those tokens, and the registry's
command aliases (``glActiveTextureARB`` -> ``glActiveTexture``) - the data behind the
``OpenGL.GL.<VENDOR>.<extension>`` and ``OpenGL.GL.VERSION.GL_x_y`` modules glemu's import hook
makes (glemu/runner/extension_modules.py).

Run:  python tools/gen_enums.py            (needs ``pip install glad2``)
"""
from __future__ import annotations

import argparse
import os
import xml.etree.ElementTree as ET
from pathlib import Path

EXTENSIONS = ("GL_WIN_phong_shading",)
GENERATED = ("# GENERATED FILE - do not edit.  "
             "Made by tools/gen_enums.py from the Khronos gl.xml registry.")


def registry_path() -> Path:
    import glad  # type: ignore[import-not-found]

    return Path(os.path.dirname(glad.__file__)) / "files" / "gl.xml"


def _gl_values(root) -> dict[str, int]:
    """Every desktop GL enum's value (negative ones as the unsigned 32- or 64-bit value)."""
    values: dict[str, int] = {}
    for enums in root.findall("enums"):
        for e in enums.findall("enum"):
            if e.get("api") not in (None, "gl"):
                continue
            v = int(e.get("value"), 0)
            if v < 0:
                v &= 0xFFFFFFFFFFFFFFFF if v < -(2**32) else 0xFFFFFFFF
            values[e.get("name")] = v
    return values


def read_registry(path: Path) -> tuple[dict[str, int], list[str]]:
    root = ET.parse(path).getroot()
    values = _gl_values(root)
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
        f"{GENERATED}\n"
        '"""The names of every OpenGL 1.0 - 2.1 command (compatibility profile)."""\n\n'
        f"GL_COMMANDS = (\n{body},\n)\n"
    )


#: Type constants every PyOpenGL GL module exports (from OpenGL.raw.GL._types): PyOpenGL's name
#: -> the registry enum whose value PyOpenGL gives it.  Two are PyOpenGL's own choices:
#: GL_UNSIGNED_INT64 is AMD's 0x8BC2, and GL_HALF_NV is 0x1401 (GL_UNSIGNED_BYTE's value, not
#: NV_half_float's 0x140B).
PYOPENGL_TYPE_CONSTANTS = {
    "GL_BYTE": "GL_BYTE", "GL_DOUBLE": "GL_DOUBLE", "GL_FALSE": "GL_FALSE", "GL_FIXED": "GL_FIXED",
    "GL_FLOAT": "GL_FLOAT", "GL_HALF_FLOAT": "GL_HALF_FLOAT", "GL_HALF_NV": "GL_UNSIGNED_BYTE",
    "GL_INT": "GL_INT", "GL_INT64": "GL_INT64_NV", "GL_SHORT": "GL_SHORT", "GL_TRUE": "GL_TRUE",
    "GL_UNSIGNED_BYTE": "GL_UNSIGNED_BYTE", "GL_UNSIGNED_INT": "GL_UNSIGNED_INT",
    "GL_UNSIGNED_INT64": "GL_UNSIGNED_INT64_AMD", "GL_UNSIGNED_SHORT": "GL_UNSIGNED_SHORT",
}


def _required(element) -> tuple[list[str], list[str]]:
    """The enum and command names a <feature> or <extension> requires for desktop GL (the
    compatibility profile: <remove> blocks are ignored, as PyOpenGL's modules ignore them)."""
    enums: list[str] = []
    commands: list[str] = []
    for req in element.findall("require"):
        if req.get("api") not in (None, "gl"):
            continue
        for e in req.findall("enum"):
            if e.get("name") not in enums:
                enums.append(e.get("name"))
        for c in req.findall("command"):
            if c.get("name") not in commands:
                commands.append(c.get("name"))
    return enums, commands


def read_modules(path: Path) -> tuple[dict, dict, dict, dict]:
    """Per desktop GL version (``GL_VERSION_1_3``) and per desktop GL extension
    (``GL_ARB_vertex_buffer_object``): (enum names, command names); the values of all those
    enums; and each aliased command's final alias (the registry's <alias> chain followed)."""
    root = ET.parse(path).getroot()
    values = _gl_values(root)
    features = {f.get("name"): _required(f) for f in root.findall("feature")
                if f.get("api") == "gl"}
    extensions = {x.get("name"): _required(x) for x in root.findall("extensions/extension")
                  if "gl" in (x.get("supported") or "").split("|")}
    direct = {}
    for c in root.findall("commands/command"):
        a = c.find("alias")
        if a is not None:
            direct[c.find("proto/name").text] = a.get("name")
    aliases = {}
    for name in direct:
        target, seen = name, set()
        while target in direct and target not in seen:
            seen.add(target)
            target = direct[target]
        aliases[name] = target
    used = {n for table in (features, extensions) for enums, _ in table.values() for n in enums}
    used |= set(PYOPENGL_TYPE_CONSTANTS.values())
    return features, extensions, {n: values[n] for n in sorted(used) if n in values}, aliases


def render_modules(features: dict, extensions: dict, values: dict, aliases: dict) -> str:
    def table(name: str, rows: dict) -> list[str]:
        out = [f"{name} = {{"]
        for key, (enums, commands) in rows.items():
            out.append(f"    {key!r}: ({' '.join(enums)!r},\n        {' '.join(commands)!r}),")
        return out + ["}", ""]

    lines = [
        GENERATED,
        '"""The Khronos registry\'s desktop GL versions and extensions: the tokens and commands',
        "each requires (space-separated names), the tokens' values and the commands' aliases.",
        '"""',
        "",
        "#: PyOpenGL's type constants (OpenGL.raw.GL._types, in every GL module) -> registry",
        "#: name.",
        f"TYPE_CONSTANTS = {PYOPENGL_TYPE_CONSTANTS!r}",
        "",
        "#: Token name -> value.",
        "VALUES = {",
    ]
    lines += [f"    {n!r}: 0x{v:X}," for n, v in values.items()]
    lines += ["}", ""]
    lines += ["#: ``GL_VERSION_x_y`` -> (token names, command names)."]
    lines += table("FEATURES", features)
    lines += ["#: ``GL_<VENDOR>_<name>`` -> (token names, command names)."]
    lines += table("EXTENSIONS", extensions)
    lines += ["#: Command -> the command it is an alias of (the <alias> chain followed)."]
    lines += ["ALIASES = {"] + [f"    {a!r}: {b!r}," for a, b in sorted(aliases.items())]
    lines += ["}", ""]
    return "\n".join(lines)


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
        GENERATED,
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
    features, extensions, values, aliases = read_modules(registry_path())
    out = Path(args.out).with_name("_registry.py")
    out.write_text(render_modules(features, extensions, values, aliases))
    print(f"wrote {len(features)} versions and {len(extensions)} extensions to {out}")


if __name__ == "__main__":
    main()
