#version 330 core
in vec3 v_normal;
in vec3 v_position;
in vec4 v_color;

uniform vec3 eye;
uniform float lit;            // 1: shade by the light; 0: the colour as given (2-D, highlights)
uniform float back_dim;       // how much darker a face seen from behind is drawn

out vec4 frag;

void main() {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(eye - v_position);
    float facing = dot(n, to_eye);
    // A headlight a little above and left of the eye, so neighbouring faces differ.
    vec3 light = normalize(to_eye + vec3(0.0, 0.0, 0.35));
    float diffuse = abs(dot(n, light));
    float shade = mix(1.0, 0.45 + 0.55 * diffuse, lit);
    vec3 rgb = v_color.rgb * shade;
    if (facing < 0.0) rgb *= back_dim;
    frag = vec4(rgb, v_color.a);
}
