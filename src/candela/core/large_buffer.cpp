#include "candela/core/large_buffer.h"

#include <sys/mman.h>

#include <new>

namespace candela {

void* map_zeroed(size_t bytes) {
  if (bytes == 0) return nullptr;
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  if (bytes >= (size_t{2} << 20)) madvise(p, bytes, MADV_HUGEPAGE);  // a hint; may be ignored
#endif
  return p;
}

void unmap(void* p, size_t bytes) {
  if (p) munmap(p, bytes);
}

}  // namespace candela
