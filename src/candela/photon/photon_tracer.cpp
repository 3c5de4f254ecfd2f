#include "candela/photon/photon_tracer.h"

#include <chrono>

#include "candela/core/log.h"
#include "candela/core/parallel.h"
#include "candela/core/render_control.h"
#include "candela/photon/volume_photon_tracer.h"

namespace candela {

namespace {

constexpr uint64_t kChunk = 8192;  // photons per task

// Traces `count` photons in chunks; store(event, out) records photons of one path into out and
// says whether the path continues. The chunks are concatenated in order, so the map does not
// depend on the schedule. Returns the number of photons emitted (all of them unless cancelled).
// With media, store_volume(event, out) records volume photons into *volume likewise.
template <class Store, class StoreVolume>
uint64_t trace_chunks(const PhotonContext& c, uint64_t count, int max_depth, uint64_t seed,
                      const lpe::Automaton* automaton, const std::atomic<bool>* cancel,
                      std::vector<Photon>* photons, Store store, std::vector<Photon>* volume,
                      StoreVolume store_volume) {
  const uint64_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<std::vector<Photon>> parts(chunks), volume_parts(c.media ? chunks : 0);
  std::vector<uint64_t> emitted(chunks, 0);
  parallel_for(static_cast<int>(chunks), [&](int chunk) {
    if (cancel && cancel->load()) return;
    const uint64_t begin = static_cast<uint64_t>(chunk) * kChunk;
    const uint64_t end = std::min(count, begin + kChunk);
    std::vector<Photon>& out = parts[chunk];
    for (uint64_t i = begin; i < end; ++i) {
      Pcg32 rng(hash_combine(seed, i), seed);
      if (c.media)
        trace_photon_path_in_media(
            c, *c.media, rng, max_depth, [&](const PhotonEvent& e) { return store(e, out); },
            [&](const VolumePhotonEvent& e) { return store_volume(e, volume_parts[chunk]); });
      else
        trace_photon_path(
            c, rng, max_depth, [&](const PhotonEvent& e) { return store(e, out); }, automaton);
    }
    emitted[chunk] = end - begin;
  });
  uint64_t total = 0, n = 0;
  for (uint64_t k = 0; k < chunks; ++k) {
    total += emitted[k];
    n += parts[k].size();
  }
  photons->reserve(n);
  for (auto& part : parts) photons->insert(photons->end(), part.begin(), part.end());
  for (auto& part : volume_parts) volume->insert(volume->end(), part.begin(), part.end());
  return total;
}

Photon make_photon(const PhotonEvent& e) {
  return Photon{glm::vec3(e.si.hit.p),
                glm::vec3(e.si.wo),
                glm::vec3(e.si.n_side),
                glm::vec3(e.power),
                e.state,
                e.depth};
}

// Divides every photon's power by the number emitted: each emission sample carries the total
// flux, so the map's photons sum to the stored share of it.
void normalise(std::vector<Photon>* photons, uint64_t emitted) {
  if (emitted == 0) return;
  const float s = static_cast<float>(1.0 / static_cast<double>(emitted));
  for (Photon& p : *photons) p.power *= s;
}

}  // namespace

lpe::Event label_bounce(const Bsdf& bsdf, const Vec3& wo, const BsdfSample& s, double u,
                        Color* weight) {
  if (s.is_delta()) return lpe::Event::kSpecular;
  const uint8_t both = kBsdfDiffuse | kBsdfGlossy;
  if ((bsdf.flags() & both) != both)
    return (s.flags & kBsdfDiffuse) ? lpe::Event::kDiffuse : lpe::Event::kGlossy;
  const BsdfLobes lobes = bsdf.eval_lobes(wo, s.wi);
  const Color f = lobes.sum();
  const double total = luminance(f);
  if (!(total > 0.0)) return (s.flags & kBsdfDiffuse) ? lpe::Event::kDiffuse : lpe::Event::kGlossy;
  const double q_diffuse = luminance(lobes.diffuse) / total;
  const bool diffuse = u < q_diffuse;
  const Color& part = diffuse ? lobes.diffuse : lobes.glossy;
  const double q = diffuse ? q_diffuse : 1.0 - q_diffuse;
  for (int c = 0; c < 3; ++c) (*weight)[c] *= f[c] > 0.0 ? part[c] / (q * f[c]) : 0.0;
  return diffuse ? lpe::Event::kDiffuse : lpe::Event::kGlossy;
}

namespace {

// Both maps' photons, unnormalised, into *global, *caustic, *volume; the emitted counts into
// *maps.
void trace_maps(const PhotonContext& c, const PhotonMapOptions& o, const std::atomic<bool>* cancel,
                PhotonMaps* maps, std::vector<Photon>* global, std::vector<Photon>* caustic,
                std::vector<Photon>* volume) {
  maps->global_emitted = trace_chunks(
      c, o.global_photons, o.max_depth, hash_combine(o.seed, 0x91), o.automaton, cancel, global,
      [&](const PhotonEvent& e, std::vector<Photon>& out) {
        if (!e.si.bsdf.is_delta_only() && e.depth <= o.global_max_depth)
          out.push_back(make_photon(e));
        return true;
      },
      volume,
      [&](const VolumePhotonEvent& e, std::vector<Photon>& out) {
        if (e.depth > 0 && e.depth <= o.max_depth - 1)
          out.push_back(Photon{glm::vec3(e.p), glm::vec3(e.wo), glm::vec3(0.0f), glm::vec3(e.power),
                               0, e.depth});
        return true;
      });
  // Caustic photons end at the first non-specular surface (stored there if they came through
  // one or more specular bounces).
  maps->caustic_emitted = trace_chunks(
      c, o.caustic_photons, o.max_depth, hash_combine(o.seed, 0xca), o.automaton, cancel, caustic,
      [&](const PhotonEvent& e, std::vector<Photon>& out) {
        if (e.si.bsdf.is_delta_only()) return true;
        if (e.caustic && e.depth <= o.max_depth - 1) out.push_back(make_photon(e));
        return false;
      },
      volume,
      [](const VolumePhotonEvent&, std::vector<Photon>&) {
        return false;  // a medium event ends L S+ D
      });
}

}  // namespace

PhotonMapEstimate estimate_photon_maps(const PhotonContext& c, const PhotonMapOptions& o) {
  // A pilot of a few thousand photons per map on seeds of its own (the maps' photons are not
  // changed by it) gives the photons stored per photon emitted.
  constexpr uint64_t kPilot = 4096;
  PhotonMapOptions pilot = o;
  pilot.global_photons = std::min(o.global_photons, kPilot);
  pilot.caustic_photons = std::min(o.caustic_photons, kPilot);
  pilot.seed = hash_combine(o.seed, 0x9170);
  PhotonMaps counts;
  std::vector<Photon> global, caustic, volume;
  trace_maps(c, pilot, current_stop_flag(), &counts, &global, &caustic, &volume);
  const auto per = [](size_t stored, uint64_t emitted) {
    return emitted ? static_cast<double>(stored) / static_cast<double>(emitted) : 0.0;
  };
  PhotonMapEstimate e;
  e.photons = per(global.size() + volume.size(), counts.global_emitted) *
                  static_cast<double>(o.global_photons) +
              per(caustic.size(), counts.caustic_emitted) * static_cast<double>(o.caustic_photons);
  // The peak per stored photon is while PhotonMap is built: the traced vector and its copy in
  // the kd-tree's order, the tree's input positions (12 bytes), its points (16), the order (4)
  // and its nodes (8 per 8 photons: photon_map.cpp, geometry/point_kd_tree.cpp); concatenating
  // the chunks before it peaks at about as much. Measured: 477 MB for 3.67M photons on the
  // Cornell box, 130 bytes each, against 145 here.
  e.bytes = e.photons * (2.0 * sizeof(Photon) + sizeof(glm::vec3) + 16.0 + 4.0 + 1.0);
  return e;
}

PhotonMaps build_photon_maps(const PhotonContext& c, const PhotonMapOptions& o,
                             const std::atomic<bool>* cancel) {
  PhotonMaps maps;
  if (!cancel) cancel = current_stop_flag();  // Ctrl-C or --time (core/render_control.h)
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Photon> global, caustic, volume;
  trace_maps(c, o, cancel, &maps, &global, &caustic, &volume);
  if (cancel->load()) {  // stopped: no kd-trees for a render that will not run
    log_warning("photon tracing stopped after {} of {} photons",
                maps.global_emitted + maps.caustic_emitted, o.global_photons + o.caustic_photons);
    return maps;
  }
  normalise(&global, maps.global_emitted);
  normalise(&caustic, maps.caustic_emitted);
  normalise(&volume, maps.global_emitted);
  const auto t1 = std::chrono::steady_clock::now();
  maps.global = PhotonMap(std::move(global));
  maps.caustic = PhotonMap(std::move(caustic));
  if (!volume.empty()) maps.volume = PhotonMap(std::move(volume));
  const auto t2 = std::chrono::steady_clock::now();
  maps.trace_s = std::chrono::duration<double>(t1 - t0).count();
  maps.build_s = std::chrono::duration<double>(t2 - t1).count();
  return maps;
}

}  // namespace candela
