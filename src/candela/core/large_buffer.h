// A zero-initialised array for large per-pixel buffers. It is mapped from the OS (fresh pages
// are zero, so nothing is written up front) and asks for transparent huge pages: a 1024x1024
// film is 32 MiB, whose 8192 first-touch page faults of 4 KiB each cost tens of milliseconds on
// a virtual machine, against 16 faults of 2 MiB. T must be trivially copyable, with all-zero
// bytes a valid value.
#pragma once

#include <cstddef>
#include <type_traits>

namespace candela {

void* map_zeroed(size_t bytes);
void unmap(void* p, size_t bytes);

template <typename T>
class LargeBuffer {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  LargeBuffer() = default;
  explicit LargeBuffer(size_t n) : data_(static_cast<T*>(map_zeroed(n * sizeof(T)))), size_(n) {}
  ~LargeBuffer() { unmap(data_, size_ * sizeof(T)); }
  LargeBuffer(LargeBuffer&& o) noexcept : data_(o.data_), size_(o.size_) {
    o.data_ = nullptr;
    o.size_ = 0;
  }
  LargeBuffer& operator=(LargeBuffer&& o) noexcept {
    if (this != &o) {
      unmap(data_, size_ * sizeof(T));
      data_ = o.data_;
      size_ = o.size_;
      o.data_ = nullptr;
      o.size_ = 0;
    }
    return *this;
  }
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;

  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  size_t size() const { return size_; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  T* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace candela
