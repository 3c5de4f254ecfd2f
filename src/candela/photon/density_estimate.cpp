#include "candela/photon/density_estimate.h"

#include <cmath>

#include "candela/core/error.h"

namespace candela {

PhotonFilter parse_photon_filter(const std::string& name) {
  if (name == "box") return PhotonFilter::kBox;
  if (name == "cone") return PhotonFilter::kCone;
  if (name == "epanechnikov") return PhotonFilter::kEpanechnikov;
  throw InputError("unknown photon filter '" + name + "'; known: box, cone, epanechnikov");
}

double filter_weight(const EstimateOptions& o, double d2, double r) {
  const double area = kPi * r * r;
  switch (o.filter) {
    case PhotonFilter::kBox:
      return 1.0 / area;
    case PhotonFilter::kCone:
      return (1.0 - std::sqrt(d2) / (o.cone_k * r)) / ((1.0 - 2.0 / (3.0 * o.cone_k)) * area);
    case PhotonFilter::kEpanechnikov:
      return (1.0 - d2 / (r * r)) * 2.0 / area;
  }
  return 0.0;
}

Color radiance_estimate(const PhotonMap& map, const EstimateOptions& o, const Vec3& x,
                        const Vec3& n_side, const Vec3& wo, const Bsdf& bsdf,
                        std::vector<PhotonNeighbor>* scratch, double* radius) {
  Color sum(0.0);
  const double r = for_each_estimate_photon(
      map, o, x, n_side, scratch,
      [&](const Photon& ph, double w) { sum += bsdf.eval(wo, Vec3(ph.wi)) * Color(ph.power) * w; });
  if (radius) *radius = r;
  return sum;
}

Color irradiance_estimate(const PhotonMap& map, const EstimateOptions& o, const Vec3& x,
                          const Vec3& n_side, std::vector<PhotonNeighbor>* scratch,
                          double* radius) {
  Color sum(0.0);
  const double r = for_each_estimate_photon(
      map, o, x, n_side, scratch, [&](const Photon& ph, double w) { sum += Color(ph.power) * w; });
  if (radius) *radius = r;
  return sum;
}

}  // namespace candela
