// POV-Ray 3.7 version of scenes/glass.json, for bench/whitted_vs_povray.sh. Same geometry,
// camera, lights, materials and depth limit as the candela scene rendered with `-i whitted`
// (OpenGL model). The mapping of each setting is in bench/pov/whitted_1980.pov and
// docs/PERFORMANCE_WHITTED.md.
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 8
  adc_bailout 0.001
  ambient_light rgb 1
}

#declare VFov = 33;
camera {
  perspective
  location <0.4, 3.0, 8.2>
  up y
  right -x * image_width / image_height   // candela is right-handed
  angle 2 * degrees(atan(tan(radians(VFov / 2)) * image_width / image_height))
  look_at <0, 0.8, 0>
}

background { rgb <0.08, 0.1, 0.16> }

// candela spot: cutoff 25 (half-angle), exponent 4, no distance attenuation. POV's spotlight
// with radius = falloff = 25 and tightness 4 is cos^4 inside the cone and 0 outside.
light_source {
  <1, 9, 4> color rgb <1.0, 0.95, 0.85>
  spotlight point_at <1, 9, 4> + <-1, -9, -4.5>
  radius 25 falloff 25 tightness 4
}
light_source { <-7, 5, 6> color rgb <0.3, 0.35, 0.45> }

// Floor: the candela quad [-10, 10]^2 at y = 0 (2 triangles), uv checker scale 20 = unit checks.
mesh {
  triangle { <-10, 0, 10>, <10, 0, 10>, <10, 0, -10> }
  triangle { <-10, 0, 10>, <10, 0, -10>, <-10, 0, -10> }
  pigment { checker color rgb <0.12, 0.16, 0.3> color rgb <0.85, 0.83, 0.78> }
  finish { ambient 0.15 diffuse 1 specular 0 reflection 0 }
}

#declare GlassFinish = finish {
  ambient 0 diffuse 0 specular 0 reflection { 0, 1 fresnel on } conserve_energy
}

// candela's shadow rays stop at glass; POV's pass through transmitting pigments. Each glass
// object has no_shadow and an opaque twin that only shadow rays see.
#declare Ball = sphere { <-1.35, 0.91, 0.7>, 0.9 };
object { Ball pigment { rgbt 1 } finish { GlassFinish } interior { ior 1.5 } no_shadow }
object { Ball pigment { rgb 0 } finish { ambient 0 diffuse 0 } no_image no_reflection }

// The slab: the candela box mesh (12 triangles, outward windings) with the same transform.
// POV's rotate <0, a, 0> is numerically the same matrix as candela's rotate [0, 1, 0, a]
// (x' = x cos a + z sin a, z' = z cos a - x sin a); only its handedness label differs.
#declare Slab = mesh {
  #local P = array[8] { <-1, -1, -1>, <-1, -1, 1>, <-1, 1, -1>, <-1, 1, 1>,
                        <1, -1, -1>, <1, -1, 1>, <1, 1, -1>, <1, 1, 1> };
  triangle { P[0], P[3], P[2] } triangle { P[0], P[1], P[3] }
  triangle { P[4], P[6], P[7] } triangle { P[4], P[7], P[5] }
  triangle { P[0], P[4], P[5] } triangle { P[0], P[5], P[1] }
  triangle { P[2], P[7], P[6] } triangle { P[2], P[3], P[7] }
  triangle { P[0], P[6], P[4] } triangle { P[0], P[2], P[6] }
  triangle { P[1], P[5], P[7] } triangle { P[1], P[7], P[3] }
  inside_vector y
  scale <1.1, 0.75, 0.15>
  rotate <0, -25, 0>
  translate <1.25, 0.76, -0.1>
};
// candela tint: k_t = (1 - F) tint at every refraction; POV: filter 1 times the pigment colour.
object { Slab pigment { rgbf <0.8, 0.95, 0.9, 1> } finish { GlassFinish } interior { ior 1.5 }
         no_shadow }
object { Slab pigment { rgb 0 } finish { ambient 0 diffuse 0 } no_image no_reflection }

sphere {
  <1.9, 0.5, -2.0>, 0.5
  pigment { rgb <0.75, 0.1, 0.08> }
  finish { ambient 0.15 diffuse 1 specular 0.7 roughness 1 / 60 }
}
sphere {
  <-1.9, 0.45, -2.3>, 0.45
  pigment { rgb <0.8, 0.6, 0.15> }
  finish { ambient 0.15 diffuse 1 specular 0.8 roughness 1 / 80 }
}
