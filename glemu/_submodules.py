"""Assemble a PyOpenGL-style flat module (GLU, GLUT) from its parts."""
from __future__ import annotations

import importlib


def star_import(namespace: dict, package: str, parts: tuple[str, ...]) -> None:
    """``from package.part import *`` for each part that exists (parts are built separately)."""
    exported: list[str] = list(namespace.get("__all__", []))
    for part in parts:
        name = f"{package}.{part}"
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        names = getattr(mod, "__all__", [n for n in vars(mod) if not n.startswith("_")])
        for n in names:
            namespace[n] = getattr(mod, n)
        exported += names
    namespace["__all__"] = exported
