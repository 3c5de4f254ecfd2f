// Issue 17 (hardening), the renderer's side: memory estimates refused before allocating
// (core/memory_budget.h), rays Embree cannot trace dropped and counted (geometry/ray.h,
// traceable), photon power kept finite in float, the bad-sample bound of the float film, and the
// full-matrix radiosity system kept solvable (row sums above 1 scaled, divergence stopped).
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "candela/core/error.h"
#include "candela/core/memory_budget.h"
#include "candela/film/film.h"
#include "candela/geometry/accel.h"
#include "candela/photon/photon_tracer.h"
#include "candela/radiosity/reciprocity.h"
#include "candela/radiosity/solvers.h"
#include "candela/render/pixel_driver.h"
#include "candela/scene/scene_json.h"

namespace candela {
namespace {

// Sets CANDELA_MEMORY_LIMIT_BYTES for one test.
struct MemoryLimit {
  explicit MemoryLimit(const char* bytes) { setenv("CANDELA_MEMORY_LIMIT_BYTES", bytes, 1); }
  ~MemoryLimit() { unsetenv("CANDELA_MEMORY_LIMIT_BYTES"); }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MemoryBudget, EnvironmentLowersTheLimit) {
  const double machine = available_memory_bytes();
  EXPECT_GT(machine, 1e6);  // /proc/meminfo is read
  MemoryLimit limit("123456");
  EXPECT_EQ(available_memory_bytes(), 123456.0);
  EXPECT_NO_THROW(require_memory(1e5, "s.json: /render/photon/count", "1e5 photons"));
  const std::string e =
      error_of([] { require_memory(1.5e7, "s.json: /render/photon/count", "1e6 photons"); });
  EXPECT_EQ(e,
            "s.json: /render/photon/count: 1e6 photons need about 15.0 MB; this machine has "
            "123 kB available");
  // A count that overflowed to NaN or inf is refused too.
  EXPECT_FALSE(error_of([] { require_memory(std::nan(""), "x", "y"); }).empty());
  EXPECT_FALSE(error_of([] { require_memory(kInfinity, "x", "y"); }).empty());
}

TEST(MemoryBudget, FilmRefusedBeforeAllocating) {
  // 1000 x 1000 needs 68 MB; 100 times less is available.
  MemoryLimit limit("680000");
  const std::string e = error_of([] { Film film(1000, 1000, "s.json: /camera/resolution"); });
  EXPECT_NE(e.find("s.json: /camera/resolution: the pixels of a 1000 x 1000 film need about 68.0 "
                   "MB"),
            std::string::npos)
      << e;
  EXPECT_NO_THROW(Film(64, 64));
  Film small(64, 64);
  EXPECT_FALSE(
      error_of([&] { small.enable_layers(std::vector<std::string>(200, "layer")); }).empty());
  // The estimate is the film's own buffers (the sums, one float RGB image per output layer).
  EXPECT_NEAR(Film::bytes_needed(100, 100, 0, false), 1e4 * (56 + 12), 1.0);
}

TEST(BadSamples, FloatFilmBound) {
  EXPECT_TRUE(valid_sample(Color(1e17)));
  EXPECT_FALSE(valid_sample(Color(1e300, 0.0, 0.0)));  // finite in double, inf in float
  EXPECT_FALSE(valid_sample(Color(0.0, kInfinity, 0.0)));
  EXPECT_FALSE(valid_sample(Color(0.0, 0.0, std::nan(""))));
}

TEST(PhotonPower, MustStayAFiniteFloat) {
  EXPECT_TRUE(photon_power_usable(Color(1.0, 0.0, 0.0)));
  EXPECT_FALSE(photon_power_usable(Color(0.0)));
  EXPECT_FALSE(photon_power_usable(Color(1e39, 1.0, 1.0)));  // beyond float
  EXPECT_FALSE(photon_power_usable(Color(std::nan(""), 1.0, 1.0)));
}

TEST(Traceable, RaysEmbreeCannotTraceAreDropped) {
  const Scene scene = load_scene_from_string(R"({
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 8]},
    "materials": {"m": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})",
                                             "t.json");
  const Accel accel(scene);
  const Ray good{Vec3(0, 0, 5), Vec3(0, 0, -1)};
  EXPECT_TRUE(traceable(good));
  EXPECT_TRUE(accel.intersect(good).has_value());
  for (const Ray& bad : {Ray{Vec3(std::ldexp(1.0, 63), 0, 5), Vec3(0, 0, -1)},
                         Ray{Vec3(0, 0, 5), Vec3(std::nan(""), 0, -1)},
                         Ray{Vec3(0, 0, 5), Vec3(0, 0, -1), 0.0, std::nan("")}}) {
    EXPECT_FALSE(traceable(bad));
    EXPECT_FALSE(accel.intersect(bad).has_value());
    EXPECT_TRUE(accel.occluded(bad));  // a shadow ray that cannot be traced carries no light
  }
}

// Two patches facing each other with "analytic" row sums above 1 (as unoccluded form factors
// behind an occluder give) and reflectance 1: without the scaling B grows without bound.
FormFactorMatrix overfull_pair() {
  FormFactorMatrix F;
  F.n = 2;
  F.f = {0.0f, 1.6f, 1.3f, 0.0f};
  return F;
}

TEST(RadiositySystem, RowsAboveOneAreScaled) {
  FormFactorMatrix F = overfull_pair();
  const RowNormalisation r = normalise_row_sums(F);
  EXPECT_EQ(r.rows, 2);
  EXPECT_NEAR(r.largest, 1.6, 1e-6);
  EXPECT_NEAR(F.row_sum(0), 1.0, 1e-6);
  EXPECT_NEAR(F.row_sum(1), 1.0, 1e-6);
  // A row that sums to 1 up to float rounding is left as it is.
  FormFactorMatrix G;
  G.n = 2;
  G.f = {0.0f, 1.0000001f, 0.5f, 0.0f};
  EXPECT_EQ(normalise_row_sums(G).rows, 0);
  EXPECT_EQ(G.f[1], 1.0000001f);
}

TEST(RadiositySystem, DivergenceStopsWithAnError) {
  const std::vector<Color> E = {Color(1.0), Color(0.0)}, rho = {Color(1.0), Color(1.0)};
  const std::vector<double> area = {1.0, 1.0};
  for (SolverKind kind : {SolverKind::kJacobi, SolverKind::kGaussSeidel, SolverKind::kShooting}) {
    FormFactorMatrix F = overfull_pair();
    SolveOptions o;
    o.kind = kind;
    o.max_iterations = 100000;
    std::vector<Color> B;
    const std::string e = error_of([&] { solve_radiosity(F, E, rho, area, o, B); });
    EXPECT_NE(e.find("solution diverges"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace candela
