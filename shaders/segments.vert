#version 330 core
// One instance a segment: a quad width_px wide in screen space between the projected ends,
// since core profile has no wide lines.
layout(location = 0) in vec2 corner;      // x: 0 at a, 1 at b; y: -1 / +1 across
layout(location = 1) in vec3 a;           // per instance
layout(location = 2) in vec3 b;
layout(location = 3) in float width_px;
layout(location = 4) in vec4 color;

uniform mat4 view_projection;
uniform vec2 viewport;
uniform float depth_bias;                 // clip-space z that brings edges a little in front
                                          // of the faces they bound

out vec4 v_color;
out float v_across;                       // -1 .. 1 across the line, for a smooth edge
out float v_width;

void main() {
    vec4 ca = view_projection * vec4(a, 1.0);
    vec4 cb = view_projection * vec4(b, 1.0);
    // Only the part in front of the near plane (z >= -w): an end behind the eye has w <= 0,
    // and dividing by it would throw the quad across the screen.
    float da = ca.z + ca.w, db = cb.z + cb.w;
    if (da < 0.0 && db < 0.0) {
        gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // beyond the far plane: clipped
        v_color = color, v_across = 0.0, v_width = width_px;
        return;
    }
    if (da < 0.0) ca = mix(ca, cb, da / (da - db));
    else if (db < 0.0) cb = mix(cb, ca, db / (db - da));
    vec2 sa = ca.xy / ca.w * viewport * 0.5;
    vec2 sb = cb.xy / cb.w * viewport * 0.5;
    vec2 dir = sb - sa;
    float len = length(dir);
    dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
    vec2 normal = vec2(-dir.y, dir.x);
    float half_w = width_px * 0.5 + 1.0;  // a pixel more for the smoothed edge
    vec4 c = mix(ca, cb, corner.x);
    vec2 s = mix(sa, sb, corner.x) + normal * corner.y * half_w
             + dir * (corner.x * 2.0 - 1.0) * width_px * 0.5;  // round-ish caps
    c.xy = s / viewport * 2.0 * c.w;
    c.z -= depth_bias;
    gl_Position = c;
    v_color = color;
    v_across = corner.y * half_w;
    v_width = width_px;
}
