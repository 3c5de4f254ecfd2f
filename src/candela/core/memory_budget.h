// Memory estimates checked before large allocations (issue 17: "resolution x spp x layers within
// memory ... photon counts and patch counts likewise"). A structure whose estimated size exceeds
// the memory this process may still use is refused with an InputError that names the setting,
// the estimate and what is available, instead of ending minutes later in std::bad_alloc or the
// OOM killer. Each caller estimates its own bytes from sizeof of the structures it allocates
// times their counts (docs/SCENE_FORMAT.md, "Memory").
#pragma once

#include <cstdint>
#include <string>

namespace candela {

// The bytes this process may still allocate: the smallest of
//   MemAvailable in /proc/meminfo (the kernel's estimate of memory available to new work
//     without swapping; proc(5), Linux 3.14+),
//   the cgroup limit less its usage (cgroup v2 memory.max - memory.current; cgroup v1
//     memory.limit_in_bytes - memory.usage_in_bytes), for containers,
//   the environment variable CANDELA_MEMORY_LIMIT_BYTES (a positive number of bytes), which
//     lets users and tests lower the limit.
// Unknown sources are skipped; with none, +inf (no check).
double available_memory_bytes();

// "40.0 GB", "12.3 MB", "512 kB": decimal units, as `free -h --si` and the figures.
std::string format_bytes(double bytes);

// Throws InputError "WHERE: WHAT need about X; this machine has Y available[ (HINT)]" when
// `bytes` exceeds available_memory_bytes(). `where` names the setting (e.g.
// "scene.json: /render/photon/count" or "--set photon.count=1e9"), `what` the structure
// ("1e+09 photons").
void require_memory(double bytes, const std::string& where, const std::string& what,
                    const std::string& hint = "");

}  // namespace candela
