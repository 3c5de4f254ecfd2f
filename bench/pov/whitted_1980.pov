// POV-Ray 3.7 version of scenes/whitted_1980.json, for bench/whitted_vs_povray.sh.
// Same geometry, camera, lights, materials and depth limit as the candela scene rendered with
// `-i whitted` (OpenGL model); see docs/PERFORMANCE_WHITTED.md for the mapping.
//
//   candela                              POV-Ray
//   ambient a (global) x a_cm            finish ambient a, pigment = a_cm (ambient_light 1)
//   diffuse d_cm, point light I          pigment d_cm, diffuse 1, light_source colour I
//   specular k_s, shininess n (Blinn)    specular k_s, roughness 1/n (Blinn half vector)
//   phong reflect k_r                    reflection k_r
//   dielectric ior 1.5 (F, 1-F)          transmit 1, reflection {0, 1 fresnel on},
//                                        conserve_energy, interior { ior 1.5 }
//   attenuation [1, 0, 0]                no fade (POV's default)
//   max_depth 8, min_weight 1e-3         max_trace_level 8, adc_bailout 1e-3
//
// candela's shadow rays stop at any surface, glass included; POV's pass through transmitting
// pigments. To cast the same hard shadow, the glass has no_shadow and an opaque twin that only
// shadow rays see (no_image no_reflection).
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 8
  adc_bailout 0.001
  ambient_light rgb 1
}

// candela's perspective camera: fov = full vertical angle, right = forward x up (right-handed),
// so POV's right vector is -x.
#declare VFov = 36;
camera {
  perspective
  location <0, 2.6, 7.5>
  up y
  right -x * image_width / image_height
  angle 2 * degrees(atan(tan(radians(VFov / 2)) * image_width / image_height))
  look_at <0, 1.1, 0>
}

background { rgb <0.35, 0.55, 0.95> }  // candela: environment radiance

light_source { <-3, 14, 10> color rgb <0.8, 0.8, 0.75> }
light_source { <9, 11, 3> color rgb <0.3, 0.3, 0.35> }

// Checkerboard floor: the candela quad (2 triangles) [-6, 6] x [-13.5, 4.5] at y = 0. candela's
// uv checker, scale [16, 24] on a 12 x 18 quad, has 0.75 checks; its `even` colour is where
// floor(x / 0.75) + floor(z / 0.75) is odd, POV's second checker colour.
mesh {
  triangle { <-6, 0, 4.5>, <6, 0, 4.5>, <6, 0, -13.5> }
  triangle { <-6, 0, 4.5>, <6, 0, -13.5>, <-6, 0, -13.5> }
  pigment { checker color rgb <0.95, 0.8, 0.1> color rgb <0.9, 0.12, 0.05> scale 0.75 }
  finish { ambient 0.2 diffuse 1 specular 0 phong 0 reflection 0 }
}

// Mirror-like phong sphere.
sphere {
  <-1.1, 1.0, -1.6>, 1.0
  pigment { rgb <0.05, 0.05, 0.06> }
  finish { ambient 0.2 diffuse 1 specular 0.9 roughness 1 / 120 reflection { 0.85 } }
}

// Glass sphere (candela dielectric: exact Fresnel, no local term).
#declare GlassBall = sphere { <0.55, 1.75, 1.2>, 0.85 };
object {
  GlassBall
  pigment { rgbt <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 specular 0 reflection { 0, 1 fresnel on } conserve_energy }
  interior { ior 1.5 }
  no_shadow
}
object {
  GlassBall
  pigment { rgb 0 }
  finish { ambient 0 diffuse 0 }
  no_image no_reflection
}
