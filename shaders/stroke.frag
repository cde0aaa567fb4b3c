// Analytic antialiasing: coverage from the distance to the stroke's edge over a
// one-pixel feather (u_feather = 1); u_feather = 0 gives hard edges, for MSAA
// or no antialiasing.
in float v_across;
in float v_halfWidth;
in vec4 v_color;

uniform float u_feather;

out vec4 o_color;

void main() {
  float outside = abs(v_across) - v_halfWidth;
  float coverage = u_feather > 0.0 ? clamp(0.5 - outside / u_feather, 0.0, 1.0)
                                   : (outside <= 0.0 ? 1.0 : 0.0);
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
