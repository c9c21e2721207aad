#version 330 core
in vec4 v_color;
in float v_across;
in float v_width;

out vec4 frag;

void main() {
    float alpha = clamp(v_width * 0.5 + 0.5 - abs(v_across), 0.0, 1.0);
    if (alpha <= 0.0) discard;
    frag = vec4(v_color.rgb, v_color.a * alpha);
}
