"""A first differential check: a Gouraud-shaded triangle and quad, pixel-identical to Mesa."""


def test_colored_triangle_and_quad(diff):
    def scene(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glOrtho(-1, 1, -1, 1, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glRotatef(10, 0, 0, 1)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(-0.8, -0.8)
        gl.glColor3f(0, 1, 0)
        gl.glVertex2f(0.8, -0.8)
        gl.glColor3f(0, 0, 1)
        gl.glVertex2f(0, 0.8)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)
        for c, v in (((1, 1, 0), (-0.9, 0.5)), ((0, 1, 1), (-0.5, 0.5)),
                     ((1, 0, 1), (-0.5, 0.9)), ((1, 1, 1), (-0.9, 0.9))):
            gl.glColor3f(*c)
            gl.glVertex2f(*v)
        gl.glEnd()

    diff.compare(scene).assert_close(max_pixels=0, min_drawn=500)
