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
uniform float depth_bias;                 // edges a little in front of the faces they bound

out vec4 v_color;
out float v_across;                       // -1 .. 1 across the line, for a smooth edge
out float v_width;

void main() {
    vec4 ca = view_projection * vec4(a, 1.0);
    vec4 cb = view_projection * vec4(b, 1.0);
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
    c.z -= depth_bias * c.w;
    gl_Position = c;
    v_color = color;
    v_across = corner.y * half_w;
    v_width = width_px;
}
