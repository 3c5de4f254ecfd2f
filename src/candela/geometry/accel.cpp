#include "candela/geometry/accel.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "candela/core/error.h"
#include "candela/core/log.h"
#include "candela/core/tbb_loops.h"
#include "candela/geometry/accel/structure.h"
#include "candela/geometry/instance_transforms.h"
#include "candela/geometry/intersect.h"
#include "candela/geometry/triangle_hit.h"
#include "candela/scene/transform.h"

namespace candela {

namespace {

constexpr float kFloatInf = std::numeric_limits<float>::infinity();

// Embree 3's memory monitor (rtcore_device.h): called with the bytes of each allocation (> 0)
// and release (< 0); counts them, refusing nothing.
bool embree_memory(void* user, ssize_t bytes, bool) {
  *static_cast<std::atomic<int64_t>*>(user) += static_cast<int64_t>(bytes);
  return true;
}

void embree_error(void*, RTCError code, const char* message) {
  log_message(LogLevel::kError,
              fmt::format("Embree error {}: {}", static_cast<int>(code), message ? message : ""));
}

// The intersect context handed to Embree, extended with the double-precision rays being traced
// so that the sphere callback intersects the exact ray, not its float rounding (the Embree 3
// manual allows appending data to RTCIntersectContext), and with the instances, so that it can
// place an instanced sphere in world space.
struct ExactContext {
  RTCIntersectContext embree;
  const Ray* rays = nullptr;  // indexed by the Embree ray id (the lane; 0 for single rays)
  const InstanceXf* instances = nullptr;  // by Embree instance id - first_instance
  unsigned first_instance = 0;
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
    // Inside an instance Embree hands over the ray in object space, with the same parameter t
    // (its direction is transformed, not renormalised), so the exact world ray meets the
    // sphere placed in world space at the same t.
    Vec3 center = s.center;
    double radius = s.radius;
    if (const unsigned inst = context->instID[0]; inst != RTC_INVALID_GEOMETRY_ID) {
      const InstanceXf& x = exact->instances[inst - exact->first_instance];
      center = x.t.point(center);
      radius *= x.sphere_scale;
    }
    const Ray& src = exact->rays[RTCRayN_id(ray, n, i)];
    const auto t = intersect_sphere(Ray{src.origin, src.direction, t_near, t_far}, center, radius);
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

// Counts a ray that is not traceable (ray.h) instead of tracing it.
bool refused(const Ray& ray, std::atomic<uint64_t>& count) {
  if (traceable(ray)) return false;
  ++count;
  return true;
}

// Fills a 16-wide packet from rays[0, count) and traces it; lanes >= count and rays that are not
// traceable (ray.h) are inactive (a miss). Returns how many were not traceable.
int trace16(RTCScene scene, const Ray* rays, int count, RTCRayHit16& rh, ExactContext context,
            bool exact = true) {
  if (count <= 0) return 0;
  alignas(64) int valid[16];
  int bad = 0;
  for (int i = 0; i < 16; ++i) {
    const bool active = i < count && traceable(rays[i]);
    valid[i] = active ? -1 : 0;
    bad += i < count && !active;
    // An inactive lane is a default ray with an empty interval (tfar < tnear, which Embree skips
    // too) and id 0, not what the previous packet left there: the sphere callback reads
    // rays[id], and with a stale id past `count` it read past the array (clang ASan,
    // GeometryTest.PacketsEqualSingleRays).
    set_lane(rh, i, active ? rays[i] : Ray{});
    if (!active) {
      rh.ray.id[i] = 0;
      rh.ray.tfar[i] = -kFloatInf;
    }
  }
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  context.rays = exact ? rays : nullptr;
  rtcIntersect16(valid, scene, &context.embree, &rh);
  return bad;
}

// Adds `shape` to `scene` as geometry `id`: a user geometry for a sphere, a triangle mesh
// otherwise. Returns the number of triangles stored.
size_t add_shape(RTCDevice device, RTCScene scene, const Shape& shape, unsigned id) {
  RTCGeometry geom;
  size_t triangles = 0;
  if (const auto* sphere = std::get_if<SphereShape>(&shape.geometry)) {
    geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, 1);
    rtcSetGeometryUserData(geom, const_cast<SphereShape*>(sphere));
    rtcSetGeometryBoundsFunction(geom, sphere_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, sphere_intersect);
    rtcSetGeometryOccludedFunction(geom, sphere_occluded);
  } else {
    const auto& mesh = std::get<TriangleMeshShape>(shape.geometry);
    geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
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
    triangles = mesh.triangles.size();
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene, geom, id);
  rtcReleaseGeometry(geom);
  return triangles;
}

}  // namespace

struct Accel::Impl {
  // render.accel other than "embree": the flat primitives and the structure over them.
  std::unique_ptr<accel::Primitives> prims;
  std::unique_ptr<accel::Structure> structure;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<RTCScene> object_scenes;        // by Scene::objects index; null if never instanced
  std::vector<InstanceXf> instances;          // by Scene::instances index
  unsigned first_instance = 0;                // Embree geometry id of instance 0 (= shape count)
  mutable std::atomic<uint64_t> untraced{0};  // rays refused by traceable() (ray.h)
  std::atomic<int64_t> embree_bytes{0};       // Embree's allocations (its memory monitor)
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    for (RTCScene s : object_scenes)
      if (s) rtcReleaseScene(s);
    if (device) rtcReleaseDevice(device);
  }
  ExactContext context(const Ray* rays) const {
    ExactContext c;
    rtcInitIntersectContext(&c.embree);
    c.rays = rays;
    c.instances = instances.data();
    c.first_instance = first_instance;
    return c;
  }
};

Accel::Accel(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
  impl_->first_instance = static_cast<unsigned>(scene.shapes.size());
  impl_->instances = instance_transforms(scene);
  if (scene.render.accel != "embree") {  // candela's own (geometry/accel/)
    impl_->prims = std::make_unique<accel::Primitives>(scene, impl_->first_instance);
    impl_->structure = accel::build_logged_structure(scene.render.accel, *impl_->prims);
    triangle_count_ = impl_->prims->triangle_count();
    bounds_ = scene_bounds(scene);
    return;
  }
#ifdef CANDELA_TSAN
  // ThreadSanitizer build (core/tbb_loops.h): Embree builds its BVHs on the calling thread.
  // Its oneTBB workers run uninstrumented code whose synchronisation TSan cannot see, so their
  // allocations and candela's bounds callbacks on them were reported as races (docs/RELIABILITY.md,
  // "ThreadSanitizer"); traversal, which candela's threads run, is the same either way.
  impl_->device = rtcNewDevice("threads=1");
#else
  impl_->device = rtcNewDevice(nullptr);
#endif
  if (!impl_->device) throw std::runtime_error("Embree: rtcNewDevice failed");
  rtcSetDeviceErrorFunction(impl_->device, embree_error, nullptr);
  rtcSetDeviceMemoryMonitorFunction(impl_->device, embree_memory, &impl_->embree_bytes);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  for (size_t id = 0; id < scene.shapes.size(); ++id)
    triangle_count_ +=
        add_shape(impl_->device, impl_->scene, scene.shapes[id], static_cast<unsigned>(id));

  // Instancing (Embree 3 manual, "RTC_GEOMETRY_TYPE_INSTANCE"): one Embree scene per instanced
  // object, built once, each placement an instance geometry holding the object-to-world matrix.
  impl_->object_scenes.assign(scene.objects.size(), nullptr);
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const ShapeInstance& instance = scene.instances[i];
    const auto o = static_cast<size_t>(instance.object);
    RTCScene& object_scene = impl_->object_scenes[o];
    if (!object_scene) {
      object_scene = rtcNewScene(impl_->device);
      rtcSetSceneBuildQuality(object_scene, RTC_BUILD_QUALITY_HIGH);
      const SceneObject& object = scene.objects[o];
      for (size_t id = 0; id < object.shapes.size(); ++id)
        triangle_count_ +=
            add_shape(impl_->device, object_scene, object.shapes[id], static_cast<unsigned>(id));
      rtcCommitScene(object_scene);
    }

    float xfm[12];  // RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR: the 4 columns of the top 3 rows
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) xfm[3 * c + r] = static_cast<float>(instance.matrix[c][r]);
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geom, object_scene);
    rtcSetGeometryTimeStepCount(geom, 1);
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(impl_->scene, geom, impl_->first_instance + static_cast<unsigned>(i));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
  bounds_ = scene_bounds(scene);
}

Accel::~Accel() {
  if (const uint64_t n = impl_->untraced.load())
    log_warning(
        "{} rays with a non-finite or too large (above 1.8e18) origin or direction "
        "were not traced",
        n);
}

Hit Accel::make_hit(const Ray& ray, unsigned inst_id, unsigned geom_id, unsigned prim_id,
                    double t_embree, double u, double v) const {
  const InstanceXf* x = nullptr;
  Hit hit;
  hit.primitive = static_cast<int>(prim_id);
  if (inst_id == RTC_INVALID_GEOMETRY_ID) {
    hit.shape = static_cast<int>(geom_id);
  } else {
    hit.shape = kInstancedShape;
    hit.instance = static_cast<int>(inst_id - impl_->first_instance);
    hit.object_shape = static_cast<int>(geom_id);
    x = &impl_->instances[static_cast<size_t>(hit.instance)];
  }
  const Shape& shape = x ? x->object->shapes[geom_id] : scene_.shapes[geom_id];
  refine_shape_hit(ray, shape, x, prim_id, t_embree, u, v, hit);
  hit.front_face = glm::dot(hit.n_geo, ray.direction) < 0.0;
  return hit;
}

size_t Accel::memory_bytes() const {
  if (impl_->structure)
    return impl_->structure->report().memory_bytes + impl_->prims->memory_bytes();
  return static_cast<size_t>(std::max<int64_t>(0, impl_->embree_bytes.load()));
}

const accel::BuildReport* Accel::structure_report() const {
  return impl_->structure ? &impl_->structure->report() : nullptr;
}

bool Accel::structure_hit(const Ray& ray, accel::PrimHit& hit) const {
  hit = accel::PrimHit{};
  hit.t = ray.t_max;
  return impl_->structure->intersect(accel::TraversalRay(ray), hit, &thread_traversal_stats());
}

Hit Accel::make_structure_hit(const Ray& ray, const accel::PrimHit& h) const {
  // kNoInstance is RTC_INVALID_GEOMETRY_ID: both are ~0u.
  const accel::PrimRef& ref = impl_->prims->ref(h.index);
  return make_hit(ray, ref.instance, ref.geom, ref.prim, h.t, h.u, h.v);
}

std::optional<Hit> Accel::intersect(const Ray& ray) const {
  if (refused(ray, impl_->untraced)) return std::nullopt;
  if (impl_->structure) {
    accel::PrimHit h;
    if (!structure_hit(ray, h)) return std::nullopt;
    return make_structure_hit(ray, h);
  }
  ExactContext context = impl_->context(&ray);
  RTCRayHit rh;
  set_ray(rh.ray, ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context.embree, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return make_hit(ray, rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u,
                  rh.hit.v);
}

bool Accel::occluded(const Ray& ray) const {
  if (refused(ray, impl_->untraced)) return true;
  if (impl_->structure)
    return impl_->structure->occluded(accel::TraversalRay(ray), ray.t_max,
                                      &thread_traversal_stats());
  ExactContext context = impl_->context(&ray);
  RTCRay r;
  set_ray(r, ray);
  rtcOccluded1(impl_->scene, &context.embree, &r);
  return r.tfar < 0.0f;
}

void Accel::intersect_coherent(std::span<const Ray> rays,
                               std::span<std::optional<Hit>> hits) const {
  CANDELA_CHECK(rays.size() == hits.size());
  if (impl_->structure) {
    for (size_t i = 0; i < rays.size(); ++i) hits[i] = intersect(rays[i]);
    return;
  }
  RTCRayHit16 rh;
  for (size_t base = 0; base < rays.size(); base += 16) {
    const int count = static_cast<int>(std::min<size_t>(16, rays.size() - base));
    const int bad = trace16(impl_->scene, rays.data() + base, count, rh, impl_->context(nullptr));
    if (bad) impl_->untraced += static_cast<uint64_t>(bad);
    for (int i = 0; i < count; ++i) {
      if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
        hits[base + i].reset();
      } else {
        hits[base + i] = make_hit(rays[base + i], rh.hit.instID[0][i], rh.hit.geomID[i],
                                  rh.hit.primID[i], rh.ray.tfar[i], rh.hit.u[i], rh.hit.v[i]);
      }
    }
  }
}

float Accel::raw_intersect(const Ray& ray) const {
  if (refused(ray, impl_->untraced)) return kFloatInf;
  if (impl_->structure) {
    accel::PrimHit h;
    return structure_hit(ray, h) ? static_cast<float>(h.t) : kFloatInf;
  }
  ExactContext context = impl_->context(nullptr);
  RTCRayHit rh;
  set_ray(rh.ray, ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context.embree, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kFloatInf : rh.ray.tfar;
}

void Accel::raw_intersect16(const Ray* rays, float* t_out, int count) const {
  if (impl_->structure) {
    for (int i = 0; i < count; ++i) t_out[i] = raw_intersect(rays[i]);
    return;
  }
  RTCRayHit16 rh;
  impl_->untraced +=
      static_cast<uint64_t>(trace16(impl_->scene, rays, count, rh, impl_->context(nullptr), false));
  for (int i = 0; i < count; ++i)
    t_out[i] = rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? kFloatInf : rh.ray.tfar[i];
}

}  // namespace candela
