// GLSL 330 core sources of the renderer (internal to render/): a lit scene shader with a
// procedural ground grid and planar-shadow mode, and a flat 2D shader for sky and overlay.
#pragma once

namespace cac::render::shaders {

// Modes of the scene fragment shader (uniform u_mode).
inline constexpr int kModeLit = 0;     // Blinn-Phong with hemisphere ambient
inline constexpr int kModeGround = 1;  // lit ground with 0.5 m / 1 m grid lines and fog
inline constexpr int kModeShadow = 2;  // flat translucent black (planar shadow)

inline constexpr const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_pos, 1.0);
  v_world = world.xyz;
  // Inverse transpose keeps normals perpendicular under the non-uniform scales of the boxes.
  v_normal = transpose(inverse(mat3(u_model))) * a_normal;
  gl_Position = u_view_proj * world;
}
)";

inline constexpr const char* kSceneFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec3 u_color;       // albedo, sRGB
uniform float u_specular;   // specular strength
uniform int u_mode;
uniform vec3 u_light_dir;   // towards the sun, unit
uniform vec3 u_eye;
uniform vec3 u_fog_color;   // sRGB, the sky at the horizon
uniform float u_shadow_alpha;
out vec4 frag;

vec3 to_linear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 to_srgb(vec3 c) { return pow(c, vec3(1.0 / 2.2)); }

// Anti-aliased grid line intensity for a line every `spacing` metres in x and z.
float grid(vec2 p, float spacing) {
  vec2 q = p / spacing;
  vec2 d = abs(fract(q - 0.5) - 0.5) / fwidth(q);
  return 1.0 - min(min(d.x, d.y), 1.0);
}

void main() {
  if (u_mode == 2) { frag = vec4(0.0, 0.0, 0.0, u_shadow_alpha); return; }
  vec3 n = normalize(v_normal);
  vec3 albedo = to_linear(u_color);
  if (u_mode == 1) {
    // Faint 0.5 m lines, stronger 1 m lines: motion reads even when the camera follows.
    float lines = max(0.35 * grid(v_world.xz, 0.5), 0.8 * grid(v_world.xz, 1.0));
    albedo = mix(albedo, albedo * 0.55, lines);
  }
  // A warm sun and a cool sky fill, in linear units; tuned by eye for a daylight look
  // where faces turned away from the sun stay readable.
  vec3 sun = vec3(1.0, 0.97, 0.9) * 0.85;
  vec3 sky_ambient = vec3(0.42, 0.47, 0.55);
  vec3 ground_ambient = vec3(0.22, 0.2, 0.18);
  vec3 ambient = mix(ground_ambient, sky_ambient, 0.5 + 0.5 * n.y);
  float diffuse = max(dot(n, u_light_dir), 0.0);
  vec3 v = normalize(u_eye - v_world);
  vec3 h = normalize(v + u_light_dir);
  float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) * u_specular : 0.0;
  vec3 c = albedo * (ambient + sun * diffuse) + sun * spec;
  c = to_srgb(c);
  if (u_mode == 1) {
    // Fade the ground from 8 m to 30 m from the eye into the horizon colour, so the grid
    // does not shimmer where its lines get thinner than a pixel.
    float fog = smoothstep(8.0, 30.0, length(v_world - u_eye));
    c = mix(c, u_fog_color, fog);
  }
  frag = vec4(c, 1.0);
}
)";

inline constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pos;    // image pixels, origin top-left
layout(location = 1) in vec4 a_color;  // sRGB + alpha
uniform mat4 u_proj;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_proj * vec4(a_pos, 0.0, 1.0);
}
)";

inline constexpr const char* kFlatFragment = R"(#version 330 core
in vec4 v_color;
out vec4 frag;
void main() { frag = v_color; }
)";

}  // namespace cac::render::shaders
