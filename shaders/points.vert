#version 330 core
// Point sprites: one vertex a point, gl_PointSize pixels square, so a million points are one
// draw call. (Instanced quads cost llvmpipe about ten times as much per point.)
layout(location = 0) in vec3 position;
layout(location = 1) in float size_px;    // diameter in pixels
layout(location = 2) in vec4 color;

uniform mat4 view_projection;
uniform float depth_bias;                 // clip-space z that pulls points in front of the
                                          // faces they lie on

out vec4 v_color;
out float v_size;

void main() {
    vec4 clip = view_projection * vec4(position, 1.0);
    clip.z -= depth_bias;
    gl_Position = clip;
    // A pixel more than the disc leaves room for its smoothed edge.
    gl_PointSize = size_px + 1.0;
    v_color = color;
    v_size = size_px;
}
