// Checkpoints of progressive renders: the film's exact state (every sum bit for bit) with what
// produced it, so that `candela render --resume FILE` continues an interrupted render and ends
// with the image an uninterrupted render with the same seed gives. Pixels are sampled pass by
// pass with seeds that depend only on (seed, pixel, pass), and a tile is the unit of work, so
// the film alone says where to continue (render_loop.h).
#pragma once

#include <optional>
#include <string>

#include "candela/film/film.h"
#include "candela/scene/scene.h"

namespace candela {

// What must be equal for a checkpoint to be continued: integrator, its settings, seed,
// max_depth, resolution, and a hash of the scene file's bytes.
std::string render_fingerprint(const Scene& scene);

// Writes atomically (temp file + rename), the checksum last. Throws InputError (with the
// system's reason) if the file cannot be written.
void write_checkpoint(const std::string& path, const Scene& scene, int spp, const Film& film);

struct CheckpointInfo {
  int spp = 0;           // the sample budget of the render that wrote it
  uint64_t samples = 0;  // samples in the film
};
// Loads the film state into `film` (sized for the scene). Throws InputError naming the file if
// it is unreadable, not a checkpoint, from a different scene or settings (saying which), or
// damaged: a checkpoint ends with the FNV-1a hash of all its bytes (Fowler, Noll, Vo; 64 bit),
// checked before the film is read, so a flipped or missing byte is refused.
CheckpointInfo read_checkpoint(const std::string& path, const Scene& scene, Film& film);

// One line for the resume message: the samples `film` has and those a render to `spp` adds
// ("37 of 256 spp done; 219 spp to render (...)"), or that it has them all already.
std::string resume_summary(const Film& film, int spp, bool unlimited_spp,
                           std::optional<double> time_budget_s);

}  // namespace candela
