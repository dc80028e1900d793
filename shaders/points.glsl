// Aliased points, GL 2.1 specification section 3.4: the square of a point of (rounded) size s
// is centred on (floor(xw) + 1/2, floor(yw) + 1/2) when s is odd and on (floor(xw + 1/2),
// floor(yw + 1/2)) when s is even, where (xw, yw) is the point's window position.  The core
// rasterizer centres it on (xw, yw) itself, so the clip-space position is moved to the centre
// the fixed-function rule gives.  The window position is first snapped to the 1/256 pixel grid
// of Mesa's rasterizer (8 subpixel bits, rounded to nearest), as Mesa does before taking the
// floor: a point at x = 5.999 is centred in pixel 6.  Needs blocks.glsl (u_viewport).
vec4 glemu_snap_point(vec4 clip, float size) {
    if (clip.w <= 0.0 || u_viewport.z <= 0.0 || u_viewport.w <= 0.0) return clip;
    vec2 win = clip.xy / clip.w * u_viewport.zw + u_viewport.xy;
    win = roundEven(win * 256.0) / 256.0;
    vec2 centre = mod(size, 2.0) == 1.0 ? floor(win) + 0.5 : floor(win + 0.5);
    return vec4((centre - u_viewport.xy) / u_viewport.zw * clip.w, clip.zw);
}

