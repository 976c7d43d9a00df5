#version 330 core
// Vertex blending on the GPU (slide "Vertex keveredés"):
//   u(t) = Σ_i w_i B_i(t) M_i⁻¹ p,   Σ w_i = 1, w_i ≥ 0.
// The lesson concatenates B_i(t) M_i⁻¹ once per bone per frame ("a gyakorlatban
// összefűzzük") and sends the products as u_bones; each vertex carries its own w_i.
layout(location = 0) in vec3 a_position;  // p, the vertex in the bind pose (model space)
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec4 a_weights;   // w_0, w_1 (w_2, w_3 unused: two bones)

uniform mat4 u_bones[2];     // B_i(t) M_i⁻¹, model space -> model space
uniform mat4 u_model;        // model -> world (the identity in this lesson)
uniform mat4 u_view;         // V: world -> eye
uniform mat4 u_projection;   // P: eye -> clip

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;

// N = adj(A)ᵀ · sign(det A) = det(A) (A⁻¹)ᵀ · sign(det A) (slide: normals, erratum 20).
// Unlike inverse(), the adjoint exists when the blend collapses the skin (twist 180°).
mat3 normal_matrix(mat3 A) {
  mat3 adjoint_transpose = mat3(cross(A[1], A[2]), cross(A[2], A[0]), cross(A[0], A[1]));
  return dot(A[0], cross(A[1], A[2])) < 0.0 ? -adjoint_transpose : adjoint_transpose;
}

void main() {
  // POI slide: Σ w_i B_i(t) M_i⁻¹, one blended matrix per vertex
  mat4 blended = a_weights[0] * u_bones[0] + a_weights[1] * u_bones[1];
  vec4 world = u_model * blended * vec4(a_position, 1.0);  // u(t), then to world
  // The normal goes through the same blended matrix, not through u_normal_matrix
  // (that one only knows u_model).
  vec3 n = normal_matrix(mat3(u_model * blended)) * a_normal;
  v_normal = dot(n, n) > 1e-12 ? n : a_normal;  // a fully collapsed ring keeps its normal
  v_world = world.xyz;
  v_color = a_color;
  gl_Position = u_projection * u_view * world;
}
