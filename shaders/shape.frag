// Signed distances in pixels (negative inside), turned into coverage over a
// one-pixel feather: the default antialiasing, about 3 ms a 720p frame on
// llvmpipe against 12-16 ms for a 4x multisampled framebuffer.
in vec2 v_local;
flat in vec4 v_shape;
flat in vec4 v_fill;
flat in vec4 v_stroke;

uniform float u_feather;

out vec4 o_color;

// Distance to the ellipse with semi-axes ab, to first order in the distance
// from the curve (exact on it), which is all a one-pixel feather needs.
float ellipseDistance(vec2 p, vec2 ab) {
  float k0 = length(p / ab);
  float k1 = length(p / (ab * ab));
  return k1 > 0.0 ? k0 * (k0 - 1.0) / k1 : -min(ab.x, ab.y);
}

// The arrow head: base from (0, -w) to (0, w), apex at (l, 0).
float triangleDistance(vec2 p, vec2 lw) {
  float l = lw.x, w = lw.y;
  vec2 n1 = normalize(vec2(w, l));
  vec2 n2 = normalize(vec2(w, -l));
  return max(-p.x, max(dot(p - vec2(0.0, w), n1), dot(p - vec2(0.0, -w), n2)));
}

float boxDistance(vec2 p, vec2 halfSize) {
  vec2 d = abs(p) - halfSize;
  return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}

float coverage(float distance) {
  return u_feather > 0.0 ? clamp(0.5 - distance / u_feather, 0.0, 1.0)
                         : (distance <= 0.0 ? 1.0 : 0.0);
}

void main() {
  float kind = v_shape.w;
  float d = kind < 0.5 ? ellipseDistance(v_local, v_shape.xy)
          : kind < 1.5 ? triangleDistance(v_local, v_shape.xy)
                       : boxDistance(v_local, v_shape.xy);
  float halfStroke = v_shape.z;
  // Inside the stroke's outer edge; and how far into the stroke band we are.
  float outer = coverage(d - halfStroke);
  float band = halfStroke > 0.0 ? 1.0 - coverage(d + halfStroke) : 0.0;
  vec4 color = mix(v_fill, v_stroke, band);
  o_color = vec4(color.rgb, color.a * outer);
}
