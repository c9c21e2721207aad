#version 330 core
// A disc with a darker rim, its edge smoothed over one pixel.
in vec4 v_color;
in float v_size;

uniform float rim_px;                     // width of the dark rim in pixels (0: none)

out vec4 frag;

void main() {
    float extent = v_size + 1.0;  // gl_PointSize
    float r = length(gl_PointCoord * 2.0 - 1.0) * extent * 0.5;  // pixels from the centre
    float radius = v_size * 0.5;
    float alpha = clamp(radius + 0.5 - r, 0.0, 1.0);
    if (alpha <= 0.0) discard;
    // No rim on points too small to show one: they would be all rim, dark specks.
    float rim = rim_px > 0.0 && v_size >= 4.0 ? clamp(r - (radius - rim_px) + 0.5, 0.0, 1.0) : 0.0;
    vec3 rgb = mix(v_color.rgb, v_color.rgb * 0.25, rim);
    frag = vec4(rgb, v_color.a * alpha);
}
