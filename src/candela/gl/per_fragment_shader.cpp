#include "candela/gl/per_fragment_shader.h"

#include <fmt/format.h>

namespace candela {

std::string per_fragment_vertex_source() {
  return R"(#version 120
attribute vec3 a_ambient;
attribute vec3 a_diffuse;
attribute vec4 a_specular;
attribute vec3 a_emission_front;
attribute vec3 a_emission_back;
attribute float a_skip_lights;
varying vec3 v_position;  // eye space
varying vec3 v_normal;    // eye space, interpolated (renormalised per fragment)
varying vec3 v_ambient;
varying vec3 v_diffuse;
varying vec4 v_specular;
varying vec3 v_emission_front;
varying vec3 v_emission_back;
varying float v_skip_lights;
void main() {
  vec4 p = gl_ModelViewMatrix * gl_Vertex;
  v_position = p.xyz / p.w;
  v_normal = gl_NormalMatrix * gl_Normal;
  v_ambient = a_ambient;
  v_diffuse = a_diffuse;
  v_specular = a_specular;
  v_emission_front = a_emission_front;
  v_emission_back = a_emission_back;
  v_skip_lights = a_skip_lights;
  gl_Position = ftransform();
}
)";
}

std::string per_fragment_fragment_source(int light_count, bool local_viewer, bool two_sided,
                                         const std::string& fog) {
  // Spec section 2.14.1, for each light i:
  //   att_i spot_i [a_cm a_cli + (n . VP_pli) d_cm d_cli + f_i (n . h_i)^s_rm s_cm s_cli]
  // with att_i = 1/(k0 + k1 d + k2 d^2) for positional lights (1 if w = 0), spot_i =
  // (P_pliV . s_dli)^s_rli inside the cone (0 outside, 1 for cutoff 180), h_i = VP_pli + VP_e
  // normalised, VP_e = unit vector to the eye (local viewer) or (0, 0, 1), f_i = 1 if
  // n . VP_pli > 0. The result is clamped to [0, 1] (section 2.14.6), then fogged (section 3.10;
  // `fog` defines fogged(), gl_fog.h).
  // One call per light with a constant index (llvmpipe runs a loop over gl_LightSource[i] with a
  // dynamic index several times slower); bit i of the skip mask is floor(mask / 2^i) mod 2.
  std::string calls;
  for (int i = 0; i < light_count; ++i)
    calls += fmt::format(
        "  if (mod(floor(v_skip_lights / {}.0), 2.0) < 1.0) c += light_term(gl_LightSource[{}], n, "
        "v);\n",
        1u << i, i);
  return fmt::format(R"(#version 120
#define LOCAL_VIEWER {}
#define TWO_SIDED {}
varying vec3 v_position;
varying vec3 v_normal;
varying vec3 v_ambient;
varying vec3 v_diffuse;
varying vec4 v_specular;
varying vec3 v_emission_front;
varying vec3 v_emission_back;
varying float v_skip_lights;
// x^e with 0^0 = 1 (GLSL leaves pow(0, e) undefined).
float power(float x, float e) {{ return e == 0.0 ? 1.0 : (x > 0.0 ? pow(x, e) : 0.0); }}
vec3 light_term(gl_LightSourceParameters light, vec3 n, vec3 v) {{
  vec4 lp = light.position;
  vec3 l = lp.w == 0.0 ? normalize(lp.xyz) : lp.xyz - v_position;
  float att = 1.0;
  if (lp.w != 0.0) {{
    float d = length(l);
    l /= d;
    att = 1.0 / (light.constantAttenuation + light.linearAttenuation * d +
                 light.quadraticAttenuation * d * d);
  }}
  if (light.spotCutoff != 180.0) {{
    float cos_axis = dot(-l, normalize(light.spotDirection));
    att *= cos_axis >= light.spotCosCutoff ? power(max(cos_axis, 0.0), light.spotExponent) : 0.0;
  }}
  if (att == 0.0) return vec3(0.0);
  vec3 term = v_ambient * light.ambient.rgb;
  float n_dot_l = dot(n, l);
  if (n_dot_l > 0.0) {{
    term += n_dot_l * v_diffuse * light.diffuse.rgb;
    vec3 h = l + v;
    float len = length(h);
    if (len > 0.0)
      term += power(max(dot(n, h / len), 0.0), v_specular.w) * v_specular.rgb * light.specular.rgb;
  }}
  return att * term;
}}
{}void main() {{
  vec3 n = normalize(v_normal);
  if (TWO_SIDED == 1 && !gl_FrontFacing) n = -n;
  vec3 v = LOCAL_VIEWER == 1 ? normalize(-v_position) : vec3(0.0, 0.0, 1.0);
  vec3 c = (gl_FrontFacing ? v_emission_front : v_emission_back) +
           v_ambient * gl_LightModel.ambient.rgb;
{}  gl_FragColor = vec4(fogged(clamp(c, 0.0, 1.0)), 1.0);
}}
)",
                     local_viewer ? 1 : 0, two_sided ? 1 : 0, fog, calls);
}

}  // namespace candela
