#version 330 core
// Flat-shaded polygons: the normal is the face's, the colour tells when it was made.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;

uniform mat4 view_projection;

out vec3 v_normal;
out vec3 v_position;
out vec4 v_color;

void main() {
    gl_Position = view_projection * vec4(position, 1.0);
    v_normal = normal;
    v_position = position;
    v_color = color;
}
