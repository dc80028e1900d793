// The accumulation buffer operations (GL 2.1 section 4.2.4) as full-framebuffer passes: one
// quad over the window, drawn with the viewport covering it and the scissor box applied.
void main() {
    vec2 corner = vec2(vec4(0.0, 1.0, 1.0, 0.0)[gl_VertexID], vec4(0.0, 0.0, 1.0, 1.0)[gl_VertexID]);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
