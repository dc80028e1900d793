"""``glemu.runner.run_script`` in the test process: the import hook, the virtual clock, seeds,
frame counting, headless input, and freeglut's behaviour (callback order, glutGet, errors,
menus, window close actions).  The scripts print what they see; the tests read it back."""
from __future__ import annotations

import random
import sys
import textwrap
import time

import numpy as np
import pytest
from glut_harness import DEMOS, write_script

from glemu.error import GLUTError, NotEmulatedError
from glemu.runner import FrameNotReached, run_script

HEADER = "import sys\nfrom OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"


def _run(tmp_path, body, capsys=None, tail="", **kwargs):
    script = write_script(tmp_path, "script.py", HEADER + textwrap.dedent(body) + tail)
    frame = run_script(str(script), **kwargs)
    out = capsys.readouterr().out if capsys is not None else ""
    return frame, out.splitlines()


SIMPLE_WINDOW = textwrap.dedent("""\
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
    glutInitWindowSize(32, 24)
    win = glutCreateWindow(b"t")
    glutDisplayFunc(display)
""")


# --------------------------------------------------------------------------- import hook

def test_opengl_modules_are_glemus_during_the_run_and_pyopengl_after(tmp_path, capsys):
    import OpenGL as real_opengl

    _frame, out = _run(tmp_path, """\
        import OpenGL, OpenGL.GL, OpenGL.GLU, OpenGL.GLUT, OpenGL.error
        import glemu.GL, glemu.GLU, glemu.GLUT, glemu.error
        from OpenGL.GL import shaders
        from OpenGL.arrays import vbo
        from OpenGL.GLUT import freeglut
        print(OpenGL.GL is glemu.GL, OpenGL.GLU is glemu.GLU, OpenGL.GLUT is glemu.GLUT,
              OpenGL.error is glemu.error, OpenGL.error.GLError is glemu.error.GLError)
        print(OpenGL.GL.__name__, OpenGL.GL.__spec__.name, freeglut.glutLeaveMainLoop is
              glutLeaveMainLoop, OpenGL.__version__.startswith("3.1"))
        try:
            import OpenGL.GL.images
        except ImportError as exc:
            print("ImportError", exc.name)
        def display():
            glutSwapBuffers()
        """, capsys, tail=SIMPLE_WINDOW + "glutMainLoop()\n")
    assert out[0] == "True True True True True"
    assert out[1] == "glemu.GL glemu.GL True True"
    assert out[2] == "ImportError OpenGL.GL.images"
    assert sys.modules["OpenGL"] is real_opengl  # the test process's PyOpenGL is back


def test_star_imports_give_pyopengls_names():
    """What ``from OpenGL.GLUT import *`` gives with PyOpenGL, glemu gives (shapes and fonts
    come from their own parts of glemu.GLUT), plus freeglut 3.4's own newer constants."""
    import OpenGL.GLUT as pyglut

    import glemu.GLUT as glut
    from glemu.GLUT import _constants

    ours, theirs = set(glut.__all__), {n for n in dir(pyglut) if n.startswith(("glut", "GLUT_"))}
    parts = ("Solid", "Wire", "Bitmap", "Stroke", "GLUT_BITMAP_", "GLUT_STROKE_")
    missing = {n for n in theirs - ours if not any(p in n for p in parts)}
    assert missing == set()
    extra = ours - theirs - {"HAVE_FREEGLUT"}
    # freeglut 3's float stroke metrics exist in libglut, not in PyOpenGL's wrapper
    header_only = set(_constants.__all__) | {"glutStrokeWidthf", "glutStrokeLengthf"}
    assert extra <= header_only, extra - header_only
    assert "GLUT_KEY_SHIFT_L" in extra  # freeglut 3.4 sends it; PyOpenGL's table lacks it


def test_error_checking_flag_is_forwarded_and_restored(tmp_path, capsys):
    from glemu import config

    _frame, out = _run(tmp_path, """\
        import OpenGL
        OpenGL.ERROR_CHECKING = False
        import glemu.config
        print(OpenGL.ERROR_CHECKING, glemu.config.ERROR_CHECKING, OpenGL.ERROR_ON_COPY)
        def display():
            glMatrixMode(12345)           # GL_INVALID_ENUM, recorded instead of raised
            print("error", glGetError())
            glutSwapBuffers()
        """, capsys, tail=SIMPLE_WINDOW + "glutMainLoop()\n")
    assert out[:2] == ["False False False", "error 1280"]
    assert config.ERROR_CHECKING is True


def test_gl_calls_without_a_context_are_ignored_during_a_run_only(tmp_path, capsys):
    """PyOpenGL hands a call made before glutCreateWindow to a driver with no context, which
    ignores it; under glemu run it has no effect either (and stderr says so once).  Outside a
    run, glemu's own API still raises NoContext."""
    from glemu import _current, config
    from glemu.error import NoContext

    script = tmp_path / "early.py"
    script.write_text(textwrap.dedent("""\
        from OpenGL.GL import *
        from OpenGL.GLUT import *
        glClearColor(1.0, 0.0, 0.0, 1.0)
        glShadeModel(GL_FLAT)
        glutInit([])
        glutInitWindowSize(16, 16)
        glutCreateWindow(b"early")
        def display():
            print("shade", glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH)
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
        glutDisplayFunc(display)
        glutMainLoop()
        """))
    frame = run_script(str(script))
    captured = capsys.readouterr()
    assert "shade True" in captured.out
    assert captured.err.count("no current GL context") == 1
    assert "glClearColor" in captured.err
    assert tuple(frame[8, 8]) == (0, 0, 0, 255)
    assert config.CALLS_WITHOUT_CONTEXT == "raise"
    saved, _current.ctx = _current.ctx, None
    try:
        import glemu.GL as G

        with pytest.raises(NoContext):
            G.glClearColor(1, 0, 0, 1)
    finally:
        _current.ctx = saved


# --------------------------------------------------------------------------- time, seeds, frames

def test_virtual_clock_steps_per_frame(tmp_path, capsys):
    real_time = time.time
    _frame, out = _run(tmp_path, """\
        import time
        def display():
            print(time.time() - 946684800, time.perf_counter(), time.monotonic(),
                  glutGet(GLUT_ELAPSED_TIME))
            glutSwapBuffers()
        def idle():
            glutPostRedisplay()
        """, capsys, tail=SIMPLE_WINDOW + "glutIdleFunc(idle)\nglutMainLoop()\n", frames=4,
        dt="0.25")
    assert out == [f"{t} {t} {t} {int(t * 1000)}" for t in (0.0, 0.25, 0.5, 0.75)]
    assert time.time is real_time


def test_timers_fire_by_virtual_time_without_waiting(tmp_path, capsys):
    start = time.monotonic()
    _frame, out = _run(tmp_path, """\
        def display():
            print("display", glutGet(GLUT_ELAPSED_TIME))
            glutSwapBuffers()
        def tick(value):
            print("tick", value, glutGet(GLUT_ELAPSED_TIME))
            glutPostRedisplay()
            glutTimerFunc(2000, tick, value + 1)
        """, capsys, tail=SIMPLE_WINDOW + "glutTimerFunc(0, tick, 1)\nglutMainLoop()\n", frames=3)
    assert time.monotonic() - start < 5
    # Timers start after frame 1; each frame moves the clock 1/60 s, a wait jumps to the timer.
    assert out == ["display 0", "tick 1 16", "display 16", "tick 2 2016", "display 2016"]


def test_random_and_numpy_are_seeded(tmp_path, capsys):
    body = """\
        import random
        import numpy as np
        print(random.random(), np.random.rand(), np.random.default_rng().integers(1000))
        def display():
            glutSwapBuffers()
        """
    state = random.getstate()
    tail = SIMPLE_WINDOW + "glutMainLoop()\n"
    _f, out0 = _run(tmp_path, body, capsys, tail=tail)
    _f, out0b = _run(tmp_path, body, capsys, tail=tail)
    _f, out7 = _run(tmp_path, body, capsys, tail=tail, seed=7)
    assert random.getstate() == state  # the test process's generator is untouched
    assert out0 == out0b != out7
    assert float(out0[0].split()[0]) == random.Random(0).random()


def test_static_script_reaches_frame_n(tmp_path, capsys):
    """A script that draws only on demand: the runner posts a redisplay after each frame."""
    _frame, out = _run(tmp_path, """\
        count = [0]
        def display():
            count[0] += 1
            print("display", count[0])
            glClear(GL_COLOR_BUFFER_BIT)
            glFlush()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE)
        glutCreateWindow(b"t")
        glutDisplayFunc(display)
        glutMainLoop()
        """, capsys, frames=3)
    assert out == ["display 1", "display 2", "display 3"]


def test_frame_not_reached_raises(tmp_path):
    script = write_script(tmp_path, "s.py", "print('no window')\n")
    with pytest.raises(FrameNotReached, match="ended after 0 frames; frame 1 was never"):
        run_script(str(script))


def test_script_exceptions_propagate_and_state_is_reset(tmp_path):
    from glemu import _current
    from glemu.GLUT import _core

    script = write_script(tmp_path, "s.py", HEADER + textwrap.dedent("""\
        def display():
            glIndexPointer(GL_FLOAT, 0, None)
        """) + SIMPLE_WINDOW + "glutMainLoop()\n")
    before = _current.ctx  # another test's context may be current in this process
    with pytest.raises(NotEmulatedError, match="glIndexPointer"):
        run_script(str(script))
    assert not _core.STATE.initialized and not _core.STATE.windows
    assert _current.ctx is before  # the script's window context is gone, the caller's is back


# --------------------------------------------------------------------------- freeglut behaviour

def test_reshape_comes_before_the_first_display(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        def display():
            print("display", [int(v) for v in glGetIntegerv(GL_VIEWPORT)])
            glutSwapBuffers()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
        glutInitWindowSize(64, 48)
        glutCreateWindow(b"t")
        glutDisplayFunc(display)
        glutReshapeFunc(lambda w, h: (print("reshape", w, h), glViewport(0, 0, w // 2, h)))
        glutWindowStatusFunc(lambda s: print("status", s))
        glutMainLoop()
        """, capsys)
    assert out == ["reshape 64 48", "status 1", "display [0, 0, 32, 48]"]


def test_default_reshape_sets_the_viewport(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        def display():
            print([int(v) for v in glGetIntegerv(GL_VIEWPORT)])
            glutSwapBuffers()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE)
        win = glutCreateWindow(b"t")
        glViewport(0, 0, 1, 1)
        glutDisplayFunc(display)
        glutVisibilityFunc(lambda s: print("visible", s == GLUT_VISIBLE))
        glutMainLoop()
        """, capsys)
    assert out == ["visible True", "[0, 0, 300, 300]"]  # freeglut's default size


def test_glutGet_reports_the_window_and_display_mode(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_ALPHA)
        glutInitWindowSize(40, 30)
        glutInitWindowPosition(5, 6)
        glutCreateWindow(b"t")
        names = ["GLUT_WINDOW_X", "GLUT_WINDOW_Y", "GLUT_WINDOW_WIDTH", "GLUT_WINDOW_HEIGHT",
                 "GLUT_WINDOW_DOUBLEBUFFER", "GLUT_WINDOW_DEPTH_SIZE", "GLUT_WINDOW_ALPHA_SIZE",
                 "GLUT_WINDOW_STENCIL_SIZE", "GLUT_WINDOW_BUFFER_SIZE", "GLUT_INIT_DISPLAY_MODE",
                 "GLUT_SCREEN_WIDTH", "GLUT_SCREEN_HEIGHT", "GLUT_WINDOW_NUM_SAMPLES",
                 "GLUT_ACTION_ON_WINDOW_CLOSE", "GLUT_INIT_STATE", "GLUT_VERSION"]
        print(" ".join(str(glutGet(globals()[n])) for n in names))
        print(glutGet(12345), glGetIntegerv(GL_DEPTH_BITS), glGetIntegerv(GL_ALPHA_BITS))
        def display():
            glutSwapBuffers()
        glutDisplayFunc(display)
        glutMainLoop()
        """, capsys)
    assert out[0] == "5 6 40 30 1 32 8 0 32 26 1280 1024 0 0 1 30400"
    assert out[1] == "-1 32 8"


def test_functions_before_glutInit_are_fatal(tmp_path):
    script = write_script(tmp_path, "s.py", HEADER + "glutCreateWindow(b'x')\n")
    with pytest.raises(GLUTError, match="<glutCreateWindow> called without first calling "
                                        "'glutInit'"):
        run_script(str(script))


@pytest.mark.parametrize("body, message", [
    ("glutInit()\nglutCreateWindow(b'x')\nglutMainLoop()\n",
     "No display callback registered for window 1"),
    ("glutInit()\nglutCreateWindow(b'x')\nglutDisplayFunc(None)\n",
     "NULL display callback not permitted"),
    ("glutInit()\nglutMainLoop()\n", "glutMainLoop called with no windows created"),
    ("glutInit()\nglutPostRedisplay()\n", "<glutPostRedisplay> called with no current window"),
])
def test_freeglut_fatal_errors(tmp_path, body, message):
    script = write_script(tmp_path, "s.py", HEADER + body)
    with pytest.raises(GLUTError, match=message):
        run_script(str(script))


@pytest.mark.parametrize("call, name", [
    ("glutInitDisplayMode(GLUT_INDEX)\nglutCreateWindow(b'x')", "GLUT_INDEX"),
    ("glutCreateWindow(b'x')\nglutCreateSubWindow(1, 0, 0, 10, 10)", "glutCreateSubWindow"),
    ("glutCreateWindow(b'x')\nglutEstablishOverlay()", "glutEstablishOverlay"),
    ("glutInitContextVersion(3, 3)\nglutInitContextProfile(GLUT_CORE_PROFILE)\n"
     "glutCreateWindow(b'x')", "glutInitContextVersion"),
])
def test_what_glemu_does_not_emulate_is_named(tmp_path, call, name):
    script = write_script(tmp_path, "s.py", HEADER + "glutInit()\n" + call + "\n")
    with pytest.raises(NotEmulatedError, match=name):
        run_script(str(script))


def test_leave_main_loop_exits_unless_told_to_return(tmp_path, capsys):
    body = """\
        def display():
            glutSwapBuffers()
            glutLeaveMainLoop()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE)
        glutCreateWindow(b"t")
        glutDisplayFunc(display)
        glutCloseFunc(lambda: print("close"))
        {option}
        glutMainLoop()
        print("returned", glutGet(GLUT_INIT_STATE))
        glutInit(sys.argv)
        glutCreateWindow(b"again")
        glutDisplayFunc(display)
        glutMainLoop()
        """
    with pytest.raises(FrameNotReached, match=r"exited \(sys.exit\(0\)\) after 1 frame"):
        _run(tmp_path, body.format(option=""), capsys, frames=2)
    assert capsys.readouterr().out.splitlines() == ["close"]
    option = "glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)"
    frame, out = _run(tmp_path, body.format(option=option), capsys, frames=2)
    assert out == ["close", "returned 0"]  # GLUT was uninitialised; glutInit works again
    assert frame.shape == (300, 300, 4)


def test_destroyed_window_gets_its_close_callback_and_ids_are_shared_with_menus(tmp_path,
                                                                               capsys):
    _frame, out = _run(tmp_path, """\
        def display():
            glutSwapBuffers()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE)
        first = glutCreateWindow(b"a")
        glutDisplayFunc(display)
        menu = glutCreateMenu(lambda v: 0)
        second = glutCreateWindow(b"b")
        glutDisplayFunc(display)
        glutCloseFunc(lambda: print("closed", glutGetWindow()))
        print("ids", first, menu, second, glutGetWindow())
        glutSetWindow(first)
        glutDestroyWindow(second)
        print("current", glutGetWindow())
        glutMainLoop()
        """, capsys, frames=2)
    assert out == ["ids 1 1 3 3", "current 1", "closed 3"]


def test_window_close_button_actions(tmp_path, capsys):
    body = """\
        def display():
            glutSwapBuffers()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE)
        glutCreateWindow(b"t")
        glutDisplayFunc(display)
        glutCloseFunc(lambda: print("close"))
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, {action})
        glutMainLoop()
        print("after loop")
        """
    with pytest.raises(FrameNotReached, match="exited"):
        _run(tmp_path, body.format(action="GLUT_ACTION_EXIT"), capsys, frames=3,
             events=["2:close"])
    assert capsys.readouterr().out.splitlines() == ["close"]
    with pytest.raises(FrameNotReached, match="ended after 1 frame"):
        _run(tmp_path, body.format(action="GLUT_ACTION_GLUTMAINLOOP_RETURNS"), capsys,
             frames=3, events=["2:close"])
    assert capsys.readouterr().out.splitlines() == ["close", "after loop"]


# --------------------------------------------------------------------------- input

INPUT_SCRIPT = """\
    def display():
        glutSwapBuffers()
    def show(*args):
        print(*args, glutGetModifiers())
    def menu(value):
        print("menu", value, glutGetMenu(), glutGetWindow())
        return 0
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE)
    glutInitWindowSize(100, 80)
    glutCreateWindow(b"t")
    glutDisplayFunc(display)
    glutKeyboardFunc(lambda k, x, y: show("key", k, x, y))
    glutKeyboardUpFunc(lambda k, x, y: show("keyup", k, x, y))
    glutSpecialFunc(lambda k, x, y: show("special", k, x, y))
    glutMouseFunc(lambda b, s, x, y: show("mouse", b, s, x, y))
    glutMotionFunc(lambda x, y: print("motion", x, y))
    glutPassiveMotionFunc(lambda x, y: print("passive", x, y))
    sub = glutCreateMenu(menu)
    glutAddMenuEntry(b"Deep", 7)
    top = glutCreateMenu(menu)
    glutAddMenuEntry(b"Top", 1)
    glutAddSubMenu(b"More", sub)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    glutMenuStatusFunc(lambda s, x, y: print("status", s, x, y))
    print("items", glutGet(GLUT_MENU_NUM_ITEMS), glutGetModifiers())
    glutMainLoop()
"""


def test_headless_input_reaches_the_callbacks(tmp_path, capsys):
    _frame, out = _run(tmp_path, INPUT_SCRIPT, capsys, frames=4, events=[
        "2:key:ctrl+a", "2:special:F5", "3:click:left:10:20", "3:motion:30:40",
        "3:menu:right:More/Deep", "3:menu:right:Top", "3:mousedown:middle:5:6",
        "3:motion:7:8"])
    assert out == [
        "items 2 0",
        "key b'\\x01' 0 0 2", "keyup b'\\x01' 0 0 2", "special 5 0 0 0",
        "passive 10 20", "mouse 0 0 10 20 0", "mouse 0 1 10 20 0", "passive 30 40",
        "status 1 30 40", "status 0 30 40", "menu 7 1 1",   # the submenu is current
        "status 1 30 40", "status 0 30 40", "menu 1 2 1",
        "passive 5 6", "mouse 1 0 5 6 0", "motion 7 8",
    ]


def test_right_button_with_a_menu_does_not_reach_the_mouse_callback(tmp_path, capsys):
    _frame, out = _run(tmp_path, INPUT_SCRIPT, capsys, frames=3,
                       events=["2:click:right:10:10", "2:key:a"])
    # The press opens glemu's (text) menu; the next key is taken by the menu (not an entry
    # key: swallowed); the release of the right button reaches nothing.
    assert "mouse 2 0 10 10 0" not in out and not any(line.startswith("key") for line in out)
    assert "status 1 10 10" in out  # GLUT_MENU_IN_USE


def test_menu_labels_are_checked(tmp_path):
    script = write_script(tmp_path, "s.py", HEADER + textwrap.dedent(INPUT_SCRIPT))
    with pytest.raises(ValueError, match="has no entry 'Nope'"):
        run_script(str(script), frames=3, events=["2:menu:right:Nope"])


def test_demo_keyboard_changes_the_frame():
    plain = run_script(str(DEMOS / "spinning_cube.py"), frames=6)
    unlit = run_script(str(DEMOS / "spinning_cube.py"), frames=6, events=["4:key:l"])
    paused = run_script(str(DEMOS / "spinning_cube.py"), frames=6, events=["2:key:space"])
    assert not np.array_equal(plain, unlit)
    assert np.array_equal(paused, run_script(str(DEMOS / "spinning_cube.py"), frames=2))


# --------------------------------------------------------------------------- more freeglut

def test_window_geometry_changes_call_reshape(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        count = [0]
        def display():
            count[0] += 1
            print("display", count[0], glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
            if count[0] == 1:
                glutReshapeWindow(50, 20)
            elif count[0] == 2:
                glutFullScreen()
            elif count[0] == 3:
                glutReshapeWindow(30, 10)      # leaves full screen first
            glutSwapBuffers()
        glutInit(sys.argv)
        glutInitDisplayMode(GLUT_DOUBLE)
        glutInitWindowSize(40, 30)
        glutCreateWindow(b"t")
        glutDisplayFunc(display)
        glutReshapeFunc(lambda w, h: print("reshape", w, h, glutGet(GLUT_FULL_SCREEN)))
        glutMainLoop()
        """, capsys, frames=4)
    assert out == ["reshape 40 30 0", "display 1 40 30", "reshape 50 20 0", "display 2 50 20",
                   "reshape 1280 1024 1", "display 3 1280 1024", "reshape 50 20 0",
                   "reshape 30 10 0", "display 4 30 10"]


def test_timers_with_the_same_due_time_fire_in_order(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        def display():
            glutSwapBuffers()
        def timer(value):
            print("timer", value, glutGet(GLUT_ELAPSED_TIME))
            if value == 2:
                glutTimerFunc(0, timer, 9)     # runs on the next main loop iteration
        """, capsys, frames=3, tail=SIMPLE_WINDOW + textwrap.dedent("""\
        for value, ms in ((1, 100), (2, 50), (3, 50), (4, 0)):
            glutTimerFunc(ms, timer, value)
        glutMainLoop()
        """))
    assert out == ["timer 4 16", "timer 2 50", "timer 3 50", "timer 9 50", "timer 1 100"]


def test_wheel_warp_and_display_string(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        glutInit(sys.argv)
        glutInitDisplayString(b"rgba double depth>=16 samples=2 stencil~4")
        print("mode", glutGet(GLUT_INIT_DISPLAY_MODE) == (GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH
              | GLUT_MULTISAMPLE | GLUT_STENCIL), glutGet(GLUT_MULTISAMPLE))
        glutInitDisplayMode(GLUT_DOUBLE)
        glutCreateWindow(b"t")
        state = {"frames": 0}
        def display():
            state["frames"] += 1
            if state["frames"] == 2:
                glutWarpPointer(11, 12)
            glutSwapBuffers()
        glutDisplayFunc(display)
        glutMouseFunc(lambda b, s, x, y: print("mouse", b, s, x, y))
        glutPassiveMotionFunc(lambda x, y: print("passive", x, y))
        glutMainLoop()
        """, capsys, frames=4, events=["2:wheel:up:5:6"])
    # Without a wheel callback the wheel is buttons 3 (up) / 4 (down), pressed and released.
    assert out == ["mode True 2", "passive 5 6", "mouse 3 0 5 6", "mouse 3 1 5 6",
                   "passive 11 12"]


def test_wheel_callback_gets_direction(tmp_path, capsys):
    _frame, out = _run(tmp_path, """\
        def display():
            glutSwapBuffers()
        """, capsys, frames=3, events=["2:wheel:down:3:4", "2:wheel:up"],
        tail=SIMPLE_WINDOW + "glutMouseWheelFunc(lambda w, d, x, y: print('wheel', w, d, x, y))"
        "\nglutMouseFunc(lambda *a: print('mouse', *a))\nglutMainLoop()\n")
    assert out == ["wheel 0 -1 3 4", "wheel 0 1 3 4"]


def test_glemu_install_maps_opengl_in_this_process(tmp_path):
    import importlib

    import glemu
    from glemu.runner import importhook

    saved = {n: m for n, m in sys.modules.items() if n == "OpenGL" or n.startswith("OpenGL.")}
    try:
        with pytest.warns(RuntimeWarning, match="PyOpenGL was imported already"):
            glemu.install()
        gl = importlib.import_module("OpenGL.GL")
        import glemu.GL

        assert gl is glemu.GL
        from OpenGL import GLUT as glut_via_attribute

        assert glut_via_attribute is importlib.import_module("glemu.GLUT")
    finally:
        importhook.uninstall()
        sys.modules.update(saved)
    assert importlib.import_module("OpenGL.GL") is saved["OpenGL.GL"]


def test_vbo_helper_feeds_vertex_arrays(tmp_path):
    frame, _out = _run(tmp_path, """\
        import numpy as np
        from OpenGL.arrays import vbo
        data = np.array([[-1, -1, 1, 0, 0], [1, -1, 1, 0, 0], [0, 1, 1, 0, 0]], np.float32)
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            buffer = vbo.VBO(data)
            with buffer:
                glEnableClientState(GL_VERTEX_ARRAY)
                glEnableClientState(GL_COLOR_ARRAY)
                glVertexPointer(2, GL_FLOAT, 20, buffer)
                glColorPointer(3, GL_FLOAT, 20, buffer + 8)
                glDrawArrays(GL_TRIANGLES, 0, 3)
            glutSwapBuffers()
        """, None, tail=SIMPLE_WINDOW + "glutMainLoop()\n")
    assert tuple(frame[12, 16, :3]) == (255, 0, 0)   # the red triangle's middle
    assert tuple(frame[1, 1, :3]) == (0, 0, 0)


def test_real_time_uses_the_real_clock(tmp_path, capsys):
    start = time.monotonic()
    _frame, out = _run(tmp_path, """\
        import time
        def display():
            print("display", time.time() > 1.5e9)
            glutSwapBuffers()
        def tick(value):
            glutPostRedisplay()
            glutTimerFunc(30, tick, 0)
        """, capsys, frames=3, real_time=True,
        tail=SIMPLE_WINDOW + "glutTimerFunc(30, tick, 0)\nglutMainLoop()\n")
    assert out == ["display True"] * 3
    assert time.monotonic() - start >= 0.055  # two real 30 ms timer waits
