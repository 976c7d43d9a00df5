#version 330 core
// Diffuse light from one fixed world direction plus ambient: orientation stays visible.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;

uniform vec4 u_tint;   // multiplies the vertex colour; alpha < 1 for ghosts
uniform vec3 u_light;  // unit vector towards the light, world space
uniform vec3 u_eye;    // camera position, world space

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  if (dot(n, u_eye - v_world) < 0.0) n = -n;  // light the side the camera sees
  float diffuse = max(dot(n, u_light), 0.0);
  frag_color = vec4(v_color * u_tint.rgb * (0.30 + 0.70 * diffuse), u_tint.a);
}
