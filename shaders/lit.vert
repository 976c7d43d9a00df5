#version 330 core
// Object space -> clip space: gl_Position = P V M p (slide: "modelViewProj").
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;

uniform mat4 u_model;          // M: object -> world
uniform mat4 u_view;           // V: world -> eye
uniform mat4 u_projection;     // P: eye -> clip
uniform mat3 u_normal_matrix;  // N = (M^-1)^T of the upper 3x3 (slide: normals)

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_color = a_color;
  gl_Position = u_projection * u_view * world;
}
