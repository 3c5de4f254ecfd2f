#include "candela/geometry/accel.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/geometry/intersect.h"

namespace candela {

namespace {

constexpr float kFloatInf = std::numeric_limits<float>::infinity();

void embree_error(void*, RTCError code, const char* message) {
  log_message(LogLevel::kError,
              fmt::format("Embree error {}: {}", static_cast<int>(code), message ? message : ""));
}

// The intersect context handed to Embree, extended with the double-precision rays being traced
// so that the sphere callback intersects the exact ray, not its float rounding (the Embree 3
// manual allows appending data to RTCIntersectContext).
struct ExactContext {
  RTCIntersectContext embree;
  const Ray* rays = nullptr;  // indexed by the Embree ray id (the lane; 0 for single rays)
};

// Embree user geometry for an analytic sphere: bounds and exact (double) intersection.
void sphere_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* s = static_cast<const SphereShape*>(args->geometryUserPtr);
  // Widen by a relative epsilon so that float rounding never clips the exact sphere.
  const double r = s->radius * (1.0 + 1e-6) + 1e-6 * max_component(glm::abs(s->center));
  args->bounds_o->lower_x = static_cast<float>(s->center.x - r);
  args->bounds_o->lower_y = static_cast<float>(s->center.y - r);
  args->bounds_o->lower_z = static_cast<float>(s->center.z - r);
  args->bounds_o->upper_x = static_cast<float>(s->center.x + r);
  args->bounds_o->upper_y = static_cast<float>(s->center.y + r);
  args->bounds_o->upper_z = static_cast<float>(s->center.z + r);
}

// Intersects lane i of an Embree ray with the sphere in double precision, using the exact ray
// from the context when there is one; returns t or -1.
double sphere_lane_t(const SphereShape& s, const RTCIntersectContext* context, RTCRayN* ray,
                     unsigned n, unsigned i) {
  const auto* exact = reinterpret_cast<const ExactContext*>(context);
  const double t_near = RTCRayN_tnear(ray, n, i), t_far = RTCRayN_tfar(ray, n, i);
  if (exact->rays) {
    const Ray& src = exact->rays[RTCRayN_id(ray, n, i)];
    const auto t =
        intersect_sphere(Ray{src.origin, src.direction, t_near, t_far}, s.center, s.radius);
    return t ? *t : -1.0;
  }
  const Vec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
  Vec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
  const double len = glm::length(d);
  d /= len;
  const auto t = intersect_sphere(Ray{o, d, t_near * len, t_far * len}, s.center, s.radius);
  return t ? *t / len : -1.0;
}

void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* s = static_cast<const SphereShape*>(args->geometryUserPtr);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const double t = sphere_lane_t(*s, args->context, ray, args->N, i);
    if (t < 0.0) continue;
    RTCRayN_tfar(ray, args->N, i) = static_cast<float>(t);
    const Vec3 o(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i),
                 RTCRayN_org_z(ray, args->N, i));
    const Vec3 d(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i),
                 RTCRayN_dir_z(ray, args->N, i));
    const Vec3 ng = o + t * d - s->center;
    RTCHitN_Ng_x(hit, args->N, i) = static_cast<float>(ng.x);
    RTCHitN_Ng_y(hit, args->N, i) = static_cast<float>(ng.y);
    RTCHitN_Ng_z(hit, args->N, i) = static_cast<float>(ng.z);
    RTCHitN_u(hit, args->N, i) = 0.0f;
    RTCHitN_v(hit, args->N, i) = 0.0f;
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
  const auto* s = static_cast<const SphereShape*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (sphere_lane_t(*s, args->context, args->ray, args->N, i) >= 0.0)
      RTCRayN_tfar(args->ray, args->N, i) = -kFloatInf;
  }
}

void set_ray(RTCRay& r, const Ray& ray) {
  r.org_x = static_cast<float>(ray.origin.x);
  r.org_y = static_cast<float>(ray.origin.y);
  r.org_z = static_cast<float>(ray.origin.z);
  r.dir_x = static_cast<float>(ray.direction.x);
  r.dir_y = static_cast<float>(ray.direction.y);
  r.dir_z = static_cast<float>(ray.direction.z);
  r.tnear = static_cast<float>(ray.t_min);
  r.tfar = std::isinf(ray.t_max) ? kFloatInf : static_cast<float>(ray.t_max);
  r.time = 0.0f;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
}

void set_lane(RTCRayHit16& rh, int i, const Ray& ray) {
  rh.ray.org_x[i] = static_cast<float>(ray.origin.x);
  rh.ray.org_y[i] = static_cast<float>(ray.origin.y);
  rh.ray.org_z[i] = static_cast<float>(ray.origin.z);
  rh.ray.dir_x[i] = static_cast<float>(ray.direction.x);
  rh.ray.dir_y[i] = static_cast<float>(ray.direction.y);
  rh.ray.dir_z[i] = static_cast<float>(ray.direction.z);
  rh.ray.tnear[i] = static_cast<float>(ray.t_min);
  rh.ray.tfar[i] = std::isinf(ray.t_max) ? kFloatInf : static_cast<float>(ray.t_max);
  rh.ray.time[i] = 0.0f;
  rh.ray.mask[i] = 0xffffffffu;
  rh.ray.id[i] = static_cast<unsigned>(i);
  rh.ray.flags[i] = 0;
  rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

// Fills a 16-wide packet from rays[0, count) and traces it; lanes >= count are inactive.
void trace16(RTCScene scene, const Ray* rays, int count, RTCRayHit16& rh, bool exact = true) {
  alignas(64) int valid[16];
  for (int i = 0; i < 16; ++i) {
    valid[i] = i < count ? -1 : 0;
    if (i < count) set_lane(rh, i, rays[i]);
  }
  ExactContext context;
  rtcInitIntersectContext(&context.embree);
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  context.rays = exact ? rays : nullptr;
  rtcIntersect16(valid, scene, &context.embree, &rh);
}

}  // namespace

struct Accel::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

Bounds3 scene_bounds(const Scene& scene) {
  Bounds3 b;
  for (const Shape& shape : scene.shapes) {
    if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
      b.extend(s->center - Vec3(s->radius));
      b.extend(s->center + Vec3(s->radius));
    } else {
      for (const Vec3& p : std::get<TriangleMeshShape>(shape.geometry).positions) b.extend(p);
    }
  }
  return b;
}

size_t scene_triangle_count(const Scene& scene) {
  size_t n = 0;
  for (const Shape& shape : scene.shapes)
    if (const auto* m = std::get_if<TriangleMeshShape>(&shape.geometry)) n += m->triangles.size();
  return n;
}

Accel::Accel(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("Embree: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(impl_->device, embree_error, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  for (size_t id = 0; id < scene.shapes.size(); ++id) {
    const Shape& shape = scene.shapes[id];
    RTCGeometry geom;
    if (const auto* sphere = std::get_if<SphereShape>(&shape.geometry)) {
      geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(geom, 1);
      rtcSetGeometryUserData(geom, const_cast<SphereShape*>(sphere));
      rtcSetGeometryBoundsFunction(geom, sphere_bounds, nullptr);
      rtcSetGeometryIntersectFunction(geom, sphere_intersect);
      rtcSetGeometryOccludedFunction(geom, sphere_occluded);
    } else {
      const auto& mesh = std::get<TriangleMeshShape>(shape.geometry);
      geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                             RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                             mesh.positions.size()));
      for (size_t i = 0; i < mesh.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) vb[3 * i + k] = static_cast<float>(mesh.positions[i][k]);
      auto* ib = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(unsigned), mesh.triangles.size()));
      for (size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
      rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
      triangle_count_ += mesh.triangles.size();
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, static_cast<unsigned>(id));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  bounds_ = scene_bounds(scene);
}

Accel::~Accel() = default;

Hit Accel::make_hit(const Ray& ray, unsigned geom_id, unsigned prim_id, double t_embree, double u,
                    double v) const {
  const Shape& shape = scene_.shapes[geom_id];
  Hit hit;
  hit.shape = static_cast<int>(geom_id);
  hit.primitive = static_cast<int>(prim_id);
  if (const auto* s = std::get_if<SphereShape>(&shape.geometry)) {
    const auto t = intersect_sphere(Ray{ray.origin, ray.direction, ray.t_min, kInfinity}, s->center,
                                    s->radius);
    hit.t = t ? *t : t_embree;
    const Vec3 n = glm::normalize(ray.at(hit.t) - s->center);
    hit.p = s->center + s->radius * n;
    hit.n_geo = hit.n_shading = n;
    hit.uv = sphere_uv(n);
    hit.material = s->material;
  } else {
    const auto& mesh = std::get<TriangleMeshShape>(shape.geometry);
    const glm::ivec3 tri = mesh.triangles[prim_id];
    const Vec3& v0 = mesh.positions[tri[0]];
    const Vec3& v1 = mesh.positions[tri[1]];
    const Vec3& v2 = mesh.positions[tri[2]];
    // Moller-Trumbore in double on the primitive Embree found, without the edge rejections, so
    // a hit Embree reports on an edge keeps its (clamped) barycentrics.
    const Vec3 e1 = v1 - v0, e2 = v2 - v0;
    double b1 = u, b2 = v, t = t_embree;
    if (const auto exact = solve_triangle(ray, v0, v1, v2)) {
      t = exact->t;
      b1 = exact->b1;
      b2 = exact->b2;
    }
    b1 = std::clamp(b1, 0.0, 1.0);
    b2 = std::clamp(b2, 0.0, 1.0 - b1);
    const double b0 = 1.0 - b1 - b2;
    hit.t = t;
    hit.p = ray.at(t);
    hit.n_geo = glm::normalize(glm::cross(e1, e2));
    if (!mesh.normals.empty()) {
      const Vec3 ns =
          b0 * mesh.normals[tri[0]] + b1 * mesh.normals[tri[1]] + b2 * mesh.normals[tri[2]];
      const double len = glm::length(ns);
      hit.n_shading = len > 0.0 ? ns / len : hit.n_geo;
    } else {
      hit.n_shading = hit.n_geo;
    }
    hit.uv = mesh.uvs.empty()
                 ? Vec2(b1, b2)
                 : b0 * mesh.uvs[tri[0]] + b1 * mesh.uvs[tri[1]] + b2 * mesh.uvs[tri[2]];
    hit.material = material_of_triangle(mesh, static_cast<int>(prim_id));
  }
  hit.front_face = glm::dot(hit.n_geo, ray.direction) < 0.0;
  return hit;
}

std::optional<Hit> Accel::intersect(const Ray& ray) const {
  ExactContext context;
  rtcInitIntersectContext(&context.embree);
  context.rays = &ray;
  RTCRayHit rh;
  set_ray(rh.ray, ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context.embree, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return make_hit(ray, rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v);
}

bool Accel::occluded(const Ray& ray) const {
  ExactContext context;
  rtcInitIntersectContext(&context.embree);
  context.rays = &ray;
  RTCRay r;
  set_ray(r, ray);
  rtcOccluded1(impl_->scene, &context.embree, &r);
  return r.tfar < 0.0f;
}

void Accel::intersect_coherent(std::span<const Ray> rays,
                               std::span<std::optional<Hit>> hits) const {
  CANDELA_CHECK(rays.size() == hits.size());
  RTCRayHit16 rh;
  for (size_t base = 0; base < rays.size(); base += 16) {
    const int count = static_cast<int>(std::min<size_t>(16, rays.size() - base));
    trace16(impl_->scene, rays.data() + base, count, rh);
    for (int i = 0; i < count; ++i) {
      if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
        hits[base + i].reset();
      } else {
        hits[base + i] = make_hit(rays[base + i], rh.hit.geomID[i], rh.hit.primID[i],
                                  rh.ray.tfar[i], rh.hit.u[i], rh.hit.v[i]);
      }
    }
  }
}

float Accel::raw_intersect(const Ray& ray) const {
  ExactContext context;
  rtcInitIntersectContext(&context.embree);
  RTCRayHit rh;
  set_ray(rh.ray, ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context.embree, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kFloatInf : rh.ray.tfar;
}

void Accel::raw_intersect16(const Ray* rays, float* t_out, int count) const {
  RTCRayHit16 rh;
  trace16(impl_->scene, rays, count, rh, false);
  for (int i = 0; i < count; ++i)
    t_out[i] = rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? kFloatInf : rh.ray.tfar[i];
}

}  // namespace candela
