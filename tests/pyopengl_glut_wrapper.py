"""Run a GLUT script on the real thing (PyOpenGL + freeglut + Mesa, on an X server) and save
frame N: the reference glemu's runner is compared with.

    python pyopengl_glut_wrapper.py SCRIPT N OUT.npy [--seed S] [--dt 1/60] [--size WxH]
                                    [--event FRAME:key:C | FRAME:special:NAME |
                                     FRAME:menu:BUTTON:Label/Label] [-- script args]

It gives the script the conditions ``glemu run --headless`` gives it, so that frames can be
compared one to one: time.time/perf_counter/monotonic on a virtual clock advanced per frame
(``--dt``), random and numpy.random seeded, idle and timer callbacks held back until frame 1 has
been presented, a redisplay posted after a frame when the script has no idle function and no
timer pending, and ``--event`` input handed to the script's own callbacks before the frame
named, at the point of the main loop where glemu delivers it (after the idle callback that
follows the previous frame; before the timer that makes the next one). freeglut's own timers
still run on real time: a timer-driven script must make one frame per timer tick. Frame N is
read with glReadPixels (the back buffer before glutSwapBuffers for a double-buffered window, the
front buffer after the display callback for a single-buffered one), saved as an (H, W, 4) uint8
array (top row first), and the process ends at once.

Only PyOpenGL and freeglut draw here: glemu is not imported.
"""
from __future__ import annotations

import math
import os
import random
import runpy
import sys
import time
from fractions import Fraction

import numpy as np


def _parse(argv: list[str]):
    script, target, out = argv[0], int(argv[1]), argv[2]
    opts = {"seed": 0, "dt": Fraction(1, 60), "size": None, "events": [], "args": []}
    i = 3
    while i < len(argv):
        a = argv[i]
        if a == "--":
            opts["args"] = argv[i + 1:]
            break
        value = argv[i + 1]
        if a == "--seed":
            opts["seed"] = int(value)
        elif a == "--dt":
            opts["dt"] = Fraction(value)
        elif a == "--size":
            w, h = value.lower().split("x")
            opts["size"] = (int(w), int(h))
        elif a == "--event":
            frame, kind, rest = value.split(":", 2)
            opts["events"].append((int(frame), kind, rest))
        else:
            raise SystemExit(f"unknown option {a}")
        i += 2
    return script, target, out, opts


def main(argv: list[str]) -> None:
    script, target, out, opts = _parse(argv)
    clock = {"t": Fraction(0)}
    epoch = 946684800
    time.time = lambda: float(epoch + clock["t"])
    time.perf_counter = lambda: float(clock["t"])
    time.monotonic = lambda: float(clock["t"])

    def _sleep(seconds):
        clock["t"] += Fraction(seconds)

    time.sleep = _sleep
    random.seed(opts["seed"])
    np.random.seed(opts["seed"])

    from OpenGL import GL, GLUT

    st = {"frames": 0, "main": None, "idle": False, "timers": 0, "keyboard": {},
          "special": {}, "menus": {}, "entries": {}, "attached": {}, "current_menu": None,
          "ready": []}
    events = sorted(opts["events"])

    orig = {name: getattr(GLUT, name) for name in (
        "glutSwapBuffers", "glutDisplayFunc", "glutIdleFunc", "glutTimerFunc",
        "glutCreateWindow", "glutKeyboardFunc", "glutSpecialFunc", "glutCreateMenu",
        "glutAddMenuEntry", "glutAddSubMenu", "glutAttachMenu", "glutSetMenu", "glutGet")}

    def read(buffer):
        GL.glFinish()
        w = orig["glutGet"](GLUT.GLUT_WINDOW_WIDTH)
        h = orig["glutGet"](GLUT.GLUT_WINDOW_HEIGHT)
        GL.glReadBuffer(buffer)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, np.uint8).reshape(h, w, 4)[::-1].copy()

    def presented(image):
        st["frames"] += 1
        if st["frames"] >= target:
            np.save(out, image)
            sys.stdout.flush()
            os._exit(0)
        clock["t"] += opts["dt"]
        due = [e for e in events if e[0] <= st["frames"] + 1]
        for e in due:
            events.remove(e)
        if due and not st["idle"] and st["timers"] > 0:
            # A timer-driven script: glemu delivers input in the iteration whose timers make
            # the next frame, so here the script's next timer delivers it first.
            st["ready"].extend(due)
        elif due:
            orig["glutTimerFunc"](0, lambda v, due=due: deliver(due), 0)
        if not st["idle"] and st["timers"] == 0:
            orig["glutTimerFunc"](0, lambda v: GLUT.glutPostWindowRedisplay(st["main"]), 0)

    def deliver(due):
        GLUT.glutSetWindow(st["main"])
        for _frame, kind, rest in due:
            if kind == "key":
                st["keyboard"][st["main"]](rest.encode("latin-1"), 0, 0)
            elif kind == "special":
                st["special"][st["main"]](int(getattr(GLUT, "GLUT_KEY_" + rest.upper())), 0, 0)
            elif kind == "menu":
                button_name, labels = rest.split(":", 1)
                button = {"left": 0, "middle": 1, "right": 2}[button_name]
                menu = st["attached"][(st["main"], button)]
                for label in labels.split("/"):
                    entry = next(e for e in st["entries"][menu] if e[0] == label)
                    if entry[2] is not None:
                        menu = entry[2]
                        continue
                    st["menus"][menu](entry[1])
            else:
                raise SystemExit(f"the reference wrapper cannot deliver {kind} events")

    def swap():
        win = GLUT.glutGetWindow()
        if win == st["main"] and orig["glutGet"](GLUT.GLUT_WINDOW_DOUBLEBUFFER):
            image = read(GL.GL_BACK) if st["frames"] + 1 >= target else None
            orig["glutSwapBuffers"]()
            presented(image)
        else:
            orig["glutSwapBuffers"]()

    def display_func(function):
        win = GLUT.glutGetWindow()

        def wrapped():
            function()
            if win == st["main"] and not orig["glutGet"](GLUT.GLUT_WINDOW_DOUBLEBUFFER):
                GL.glFlush()
                presented(read(GL.GL_FRONT) if st["frames"] + 1 >= target else None)
        return orig["glutDisplayFunc"](wrapped)

    def idle_func(function):
        st["idle"] = function is not None
        if function is None:
            return orig["glutIdleFunc"](None)

        def gated():
            if st["frames"] >= 1:
                function()
        return orig["glutIdleFunc"](gated)

    def timer_func(ms, function, value):
        st["timers"] += 1

        def fire(v):
            if st["frames"] < 1:
                orig["glutTimerFunc"](1, fire, v)
                return
            st["timers"] -= 1
            if st["ready"]:
                ready, st["ready"] = st["ready"], []
                deliver(ready)
            function(v)
        return orig["glutTimerFunc"](ms, fire, value)

    def create_window(title):
        if st["main"] is None and opts["size"] is not None:
            GLUT.glutInitWindowSize(*opts["size"])
        win = orig["glutCreateWindow"](title)
        if st["main"] is None:
            st["main"] = win
        return win

    def keyboard_func(function):
        st["keyboard"][GLUT.glutGetWindow()] = function
        return GLUT_keyboard(function)

    def special_func(function):
        st["special"][GLUT.glutGetWindow()] = function
        return GLUT_special(function)

    def create_menu(function):
        menu = orig["glutCreateMenu"](function)
        st["menus"][menu] = function
        st["entries"][menu] = []
        st["current_menu"] = menu
        return menu

    def set_menu(menu):
        st["current_menu"] = menu
        return orig["glutSetMenu"](menu)

    def add_entry(label, value):
        text = label.decode() if isinstance(label, bytes) else label
        st["entries"][st["current_menu"]].append((text, value, None))
        return orig["glutAddMenuEntry"](label, value)

    def add_submenu(label, sub):
        text = label.decode() if isinstance(label, bytes) else label
        st["entries"][st["current_menu"]].append((text, None, sub))
        return orig["glutAddSubMenu"](label, sub)

    def attach(button):
        st["attached"][(GLUT.glutGetWindow(), int(button))] = st["current_menu"]
        return orig["glutAttachMenu"](button)

    def glut_get(what):
        if what == GLUT.GLUT_ELAPSED_TIME:
            return math.floor(clock["t"] * 1000)
        return orig["glutGet"](what)

    GLUT_keyboard, GLUT_special = orig["glutKeyboardFunc"], orig["glutSpecialFunc"]
    GLUT.glutSwapBuffers = swap
    GLUT.glutDisplayFunc = display_func
    GLUT.glutIdleFunc = idle_func
    GLUT.glutTimerFunc = timer_func
    GLUT.glutCreateWindow = create_window
    GLUT.glutKeyboardFunc = keyboard_func
    GLUT.glutSpecialFunc = special_func
    GLUT.glutCreateMenu = create_menu
    GLUT.glutSetMenu = set_menu
    GLUT.glutAddMenuEntry = add_entry
    GLUT.glutAddSubMenu = add_submenu
    GLUT.glutAttachMenu = attach
    GLUT.glutGet = glut_get

    sys.argv = [script, *opts["args"]]
    sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
    runpy.run_path(script, run_name="__main__")
    sys.stderr.write(f"the script ended after {st['frames']} frames, before frame {target}\n")
    sys.exit(3)


if __name__ == "__main__":
    main(sys.argv[1:])
