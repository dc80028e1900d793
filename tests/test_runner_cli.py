"""``glemu run`` as a user runs it (``python -m glemu run`` in a subprocess): snapshots, exit
codes, tracebacks, the not-emulated message, frames never reached, determinism, --size."""
from __future__ import annotations

import textwrap

import pytest
from glut_harness import DEMOS, differing, glemu_run, load_png, write_script

HEADER = "import sys\nfrom OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
WINDOW = textwrap.dedent("""\
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
    glutInitWindowSize(40, 30)
    glutCreateWindow(b"t")
    glutDisplayFunc(display)
""")


def _script(tmp_path, name, body, tail=""):
    return write_script(tmp_path, name, HEADER + textwrap.dedent(body) + tail)


def test_snapshot_is_frame_n_and_exit_status_0(tmp_path):
    out = tmp_path / "frame.png"
    proc = glemu_run(["--headless", "--frames", "4", "--snapshot", str(out),
                      str(DEMOS / "orbits.py")])
    assert proc.returncode == 0, proc.stderr
    from glemu.runner import run_script

    image = load_png(out)
    assert image.shape == (225, 300, 4)
    # The subprocess's frame 4 is the in-process frame 4, and not frame 3 (the planets move).
    assert differing(image, run_script(str(DEMOS / "orbits.py"), frames=4)) == 0
    assert differing(image, run_script(str(DEMOS / "orbits.py"), frames=3)) > 0


def test_two_runs_are_byte_identical(tmp_path):
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    for out in (a, b):
        proc = glemu_run(["--headless", "--frames", "12", "--snapshot", str(out),
                          str(DEMOS / "spinning_cube.py")])
        assert proc.returncode == 0, proc.stderr
    assert a.read_bytes() == b.read_bytes()


def test_seed_changes_random_content(tmp_path):
    frames = {}
    for seed in ("0", "0", "7"):
        out = tmp_path / f"s{seed}-{len(frames)}.png"
        proc = glemu_run(["--headless", "--seed", seed, "--snapshot", str(out),
                          str(DEMOS / "orbits.py")])
        assert proc.returncode == 0, proc.stderr
        frames.setdefault(seed, []).append(load_png(out))
    assert differing(frames["0"][0], frames["0"][1]) == 0
    assert differing(frames["0"][0], frames["7"][0]) > 0  # another star field


def test_size_overrides_glutInitWindowSize(tmp_path):
    script = _script(tmp_path, "size.py", """\
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
        def reshape(w, h):
            print("reshape", w, h, glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
        """, WINDOW + "glutReshapeFunc(reshape)\nglutMainLoop()\n")
    out = tmp_path / "size.png"
    proc = glemu_run(["--headless", "--size", "120x90", "--snapshot", str(out), str(script)])
    assert proc.returncode == 0, proc.stderr
    assert load_png(out).shape == (90, 120, 4)
    assert "reshape 120 90 120 90" in proc.stdout


def test_script_exception_exits_1_with_its_own_traceback(tmp_path):
    script = _script(tmp_path, "boom.py", """\
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            raise ValueError("boom in display")
        """, WINDOW + "glutMainLoop()\n")
    proc = glemu_run(["--headless", str(script)])
    assert proc.returncode == 1
    assert f'File "{script}", line 6, in display' in proc.stderr
    assert f'File "{script}", line 12, in <module>' in proc.stderr
    assert proc.stderr.rstrip().endswith("ValueError: boom in display")
    assert "runpy" not in proc.stderr and "glemu/runner" not in proc.stderr


def test_not_emulated_names_the_function_and_the_call(tmp_path):
    script = _script(tmp_path, "evaluators.py", """\
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            glIndexPointer(GL_FLOAT, 0, None)
            glutSwapBuffers()
        """, WINDOW + "glutMainLoop()\n")
    proc = glemu_run(["--headless", str(script)])
    assert proc.returncode == 1
    last = proc.stderr.strip().splitlines()[-1]
    assert "glIndexPointer is not emulated by glemu" in last
    assert f"{script}:6 (in display)" in last


def test_unemulated_opengl_module_is_an_import_error(tmp_path):
    script = write_script(tmp_path, "ext.py",
                          "from OpenGL.GLE import *\n")
    proc = glemu_run(["--headless", str(script)])
    assert proc.returncode == 1
    assert "ModuleNotFoundError: No module named 'OpenGL.GLE'" in proc.stderr
    assert "glemu does not emulate it" in proc.stderr


def test_script_ending_before_frame_n_is_an_error(tmp_path):
    script = _script(tmp_path, "short.py", """\
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
        """, WINDOW + "glutMainLoopEvent()\nglutMainLoopEvent()\n")
    proc = glemu_run(["--headless", "--frames", "3", str(script)])
    assert proc.returncode == 1
    assert "the script ended after 0 frames; frame 3 was never reached" in proc.stderr


def test_idle_that_never_redisplays_is_an_error_not_a_hang(tmp_path):
    script = _script(tmp_path, "stuck.py", """\
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
        def idle():
            pass
        """, WINDOW + "glutIdleFunc(idle)\nglutMainLoop()\n")
    proc = glemu_run(["--headless", "--frames", "2", str(script)], timeout=30)
    assert proc.returncode == 1
    assert "frame 2 was never reached" in proc.stderr
    assert "the idle function never posted a redisplay" in proc.stderr


def test_sys_exit_in_a_callback_ends_the_program(tmp_path):
    script = _script(tmp_path, "quit.py", """\
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
        def keyboard(key, x, y):
            print("key", key)
            sys.exit(4)
        """, WINDOW + "glutKeyboardFunc(keyboard)\nglutMainLoop()\nprint('after loop')\n")
    proc = glemu_run(["--headless", "--frames", "5", "--event", "2:key:q", str(script)])
    # PyOpenGL's ctypes callbacks print the SystemExit and carry on; glemu ends the program
    # with the status it was given (and says frame 5 never came).
    assert proc.returncode == 4
    assert "key b'q'" in proc.stdout and "after loop" not in proc.stdout
    assert "exited (sys.exit(4)) after 1 frame; frame 5 was never reached" in proc.stderr


def test_script_arguments_reach_sys_argv_and_glutInit(tmp_path):
    script = _script(tmp_path, "args.py", """\
        print("argv", sys.argv[1:])
        print("glutInit", glutInit(sys.argv)[1:])
        def display():
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()
        glutCreateWindow(b"t")
        glutDisplayFunc(display)
        print("geometry", glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT))
        glutMainLoop()
        """)
    proc = glemu_run(["--headless", str(script), "one", "-geometry", "50x60+1+2", "two"])
    assert proc.returncode == 0, proc.stderr
    assert "argv ['one', '-geometry', '50x60+1+2', 'two']" in proc.stdout
    assert "glutInit [b'one', b'two']" in proc.stdout  # GLUT takes its own options out
    assert "geometry 50 60" in proc.stdout


@pytest.mark.parametrize("args, message", [
    (["--size", "big", "x.py"], "expected WIDTHxHEIGHT"),
    (["--frames", "0", "x.py"], "must be at least 1"),
    (["--headless", "--event", "1:key:a", "DEMO"], "frame must be 2 or more"),
    (["--headless", "missing.py"], "no such script"),
])
def test_bad_options_exit_2(args, message):
    args = [str(DEMOS / "orbits.py") if a == "DEMO" else a for a in args]
    proc = glemu_run(args)
    assert proc.returncode == 2
    assert message in proc.stderr


def test_cli_in_process_and_help():
    from glemu.cli import build_parser, main

    assert "run" in build_parser().format_help()
    code = main(["run", "--headless", "--frames", "2", str(DEMOS / "spinning_cube.py")])
    assert code == 0
