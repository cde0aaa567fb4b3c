// Thick lines as triangles built on the CPU (core-profile lines are 1 px wide).
// Positions are in pixels, y down; a_across is the signed distance from the
// stroke's centre line, so that the fragment shader can feather its edges.
layout(location = 0) in vec2 a_position;
layout(location = 1) in float a_across;
layout(location = 2) in float a_halfWidth;
layout(location = 3) in vec4 a_color;

uniform vec2 u_viewport;

out float v_across;
out float v_halfWidth;
out vec4 v_color;

void main() {
  gl_Position = vec4(a_position.x / u_viewport.x * 2.0 - 1.0,
                     1.0 - a_position.y / u_viewport.y * 2.0, 0.0, 1.0);
  v_across = a_across;
  v_halfWidth = a_halfWidth;
  v_color = a_color;
}
