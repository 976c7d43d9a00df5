#version 330 core
// Lines of the ground grid and of the view volumes: no lighting.
layout(location = 0) in vec3 a_position;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

void main() { gl_Position = u_projection * u_view * u_model * vec4(a_position, 1.0); }
