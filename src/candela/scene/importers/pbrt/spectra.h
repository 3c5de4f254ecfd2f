// pbrt-v4 spectra -> candela's linear sRGB (pbrt-v4 src/pbrt/util/spectrum.cpp, colorspace.cpp).
//
// What an RGB value means in pbrt-v4: "rgb L" of a light is an RGBIlluminantSpectrum (the RGB's
// sigmoid spectrum times the colour space's illuminant, D65 for sRGB), and the lights divide
// their scale by SpectrumToPhotometric(L), which for an RGBIlluminantSpectrum is the luminance of
// the illuminant alone (lights.cpp, PointLight::Create etc.). The default "cie1931" sensor
// (film.cpp, PixelSensor) records XYZ = integral of L * xyz_bar and the RGB film converts XYZ to
// sRGB, so "rgb L [r g b]" renders as (r, g, b) in an sRGB film (up to the sigmoid fit), and
// reflectances
// ("rgb reflectance", RGBAlbedoSpectrum) likewise: RGB passes through unchanged.
// Any other emission spectrum (blackbody, sampled, named) is normalised by the same division to a
// luminance of 1 (times "scale"), so only its chromaticity matters: XYZ / Y -> sRGB.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "candela/core/math.h"
#include "candela/core/spectrum.h"

namespace candela::pbrt {

// CIE 1931 2-degree colour matching functions, the multi-lobe analytic fit of Wyman, Sloan and
// Shirley, "Simple Analytic Approximations to the CIE XYZ Color Matching Functions", JCGT 2(2),
// 2013 (their equation 2). lambda in nm.
Vec3 cie1931_xyz(double lambda_nm);

// XYZ -> linear sRGB (IEC 61966-2-1, D65 white), as pbrt-v4's RGBColorSpace::sRGB->RGBFromXYZ.
Color xyz_to_linear_srgb(const Vec3& xyz);

// Planck's law B(lambda, T) (pbrt-v4 spectrum.h Blackbody); lambda in nm, T in kelvin.
double planck(double lambda_nm, double kelvin);

// A blackbody emitter of temperature T as pbrt-v4 renders it: luminance 1 (BlackbodySpectrum is
// normalised to a peak of 1, then the light divides by its luminance), colour from CIE 1931.
Color blackbody_rgb(double kelvin);

// A piecewise-linear sampled spectrum (lambda, value pairs) as an emission: luminance 1.
Color sampled_illuminant_rgb(const std::vector<double>& lambda_value_pairs);
// ... as a reflectance: its RGB under an equal-energy light, divided channel by channel by that
// of a perfect white (so a constant spectrum c gives exactly (c, c, c)). Approximate: pbrt-v4
// samples the spectrum per wavelength.
Color sampled_reflectance_rgb(const std::vector<double>& lambda_value_pairs);

// pbrt-v4's named spectra (spectrum.cpp, namedSpectra): "metal-Cu-eta" / "metal-Cu-k" -> the
// candela conductor preset of that metal; "glass-BK7" ... -> the index of refraction at 550 nm
// (from pbrt-v4's own tables); "stdillum-D65" -> white (1, 1, 1) as an emission.
struct NamedSpectrum {
  enum class Kind { kMetalEta, kMetalK, kGlass, kWhiteIlluminant } kind;
  std::string metal;  // candela conductor preset name, for kMetalEta / kMetalK
  double ior = 0;     // for kGlass
};
std::optional<NamedSpectrum> find_named_spectrum(const std::string& name);
std::string named_spectrum_list();

}  // namespace candela::pbrt
