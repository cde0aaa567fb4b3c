// Filled and outlined shapes (ellipse, triangle, box) as one quad each: the
// fragment shader evaluates the shape's signed distance in its own frame.
layout(location = 0) in vec2 a_position;    // pixels, y down
layout(location = 1) in vec2 a_local;       // pixels, in the shape's frame
layout(location = 2) in vec4 a_shape;       // size.x, size.y, stroke half-width, kind
layout(location = 3) in vec4 a_fill;
layout(location = 4) in vec4 a_stroke;

uniform vec2 u_viewport;

out vec2 v_local;
flat out vec4 v_shape;
flat out vec4 v_fill;
flat out vec4 v_stroke;

void main() {
  gl_Position = vec4(a_position.x / u_viewport.x * 2.0 - 1.0,
                     1.0 - a_position.y / u_viewport.y * 2.0, 0.0, 1.0);
  v_local = a_local;
  v_shape = a_shape;
  v_fill = a_fill;
  v_stroke = a_stroke;
}
