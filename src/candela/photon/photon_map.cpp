#include "candela/photon/photon_map.h"

#include <algorithm>
#include <nanoflann.hpp>

namespace candela {

namespace {

// nanoflann's dataset adaptor over the photons' positions.
// It points at the vector's buffer, which keeps its address when the PhotonMap is moved.
struct Cloud {
  const Photon* photons;
  size_t count;
  size_t kdtree_get_point_count() const { return count; }
  float kdtree_get_pt(size_t i, size_t dim) const { return photons[i].p[static_cast<int>(dim)]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;
  }
};

// The k nearest within a maximum radius: a bounded max-heap whose worst distance starts at
// max_radius^2, so the search prunes by that radius from the start (nanoflann's KNNResultSet
// starts at infinity).
class BoundedKnn {
 public:
  BoundedKnn(size_t k, float max_d2, std::vector<PhotonNeighbor>* out)
      : k_(k), max_d2_(max_d2), out_(out) {}
  bool full() const { return out_->size() == k_; }
  float worstDist() const { return full() ? out_->front().d2 : max_d2_; }
  bool addPoint(float d2, uint32_t index) {
    if (d2 >= worstDist()) return true;
    const auto less = [](const PhotonNeighbor& a, const PhotonNeighbor& b) { return a.d2 < b.d2; };
    if (full()) {
      std::pop_heap(out_->begin(), out_->end(), less);
      out_->pop_back();
    }
    out_->push_back({index, d2});
    std::push_heap(out_->begin(), out_->end(), less);
    return true;
  }

 private:
  size_t k_;
  float max_d2_;
  std::vector<PhotonNeighbor>* out_;
};

// Every point within a radius.
class WithinRadius {
 public:
  WithinRadius(float r2, std::vector<PhotonNeighbor>* out) : r2_(r2), out_(out) {}
  bool full() const { return true; }
  float worstDist() const { return r2_; }
  bool addPoint(float d2, uint32_t index) {
    if (d2 < r2_) out_->push_back({index, d2});
    return true;
  }

 private:
  float r2_;
  std::vector<PhotonNeighbor>* out_;
};

void sort_by_distance(std::vector<PhotonNeighbor>* out) {
  std::sort(out->begin(), out->end(), [](const PhotonNeighbor& a, const PhotonNeighbor& b) {
    return a.d2 < b.d2 || (a.d2 == b.d2 && a.index < b.index);
  });
}

}  // namespace

struct PhotonMap::Tree {
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>,
                                                    Cloud, 3, uint32_t>;
  Cloud cloud;
  Index index;
  explicit Tree(const std::vector<Photon>& photons)
      : cloud{photons.data(), photons.size()},
        index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(8)) {}
};

PhotonMap::PhotonMap() = default;
PhotonMap::~PhotonMap() = default;
PhotonMap::PhotonMap(PhotonMap&&) noexcept = default;
PhotonMap& PhotonMap::operator=(PhotonMap&&) noexcept = default;

PhotonMap::PhotonMap(std::vector<Photon> photons) : photons_(std::move(photons)) {
  if (!photons_.empty()) tree_ = std::make_unique<Tree>(photons_);
}

void PhotonMap::nearest(const Vec3& p, int k, double max_radius,
                        std::vector<PhotonNeighbor>* out) const {
  out->clear();
  if (!tree_ || k <= 0) return;
  const float q[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
  const double r2 = max_radius * max_radius;
  BoundedKnn result(static_cast<size_t>(k), static_cast<float>(std::min(r2, 3.0e38)), out);
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
  sort_by_distance(out);
}

void PhotonMap::within(const Vec3& p, double r, std::vector<PhotonNeighbor>* out) const {
  out->clear();
  if (!tree_) return;
  const float q[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
  WithinRadius result(static_cast<float>(r * r), out);
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
}

void nearest_brute_force(const std::vector<Photon>& photons, const Vec3& p, int k,
                         double max_radius, std::vector<PhotonNeighbor>* out) {
  out->clear();
  const glm::vec3 q(p);
  const float r2 = static_cast<float>(max_radius * max_radius);
  for (size_t i = 0; i < photons.size(); ++i) {
    const glm::vec3 d = photons[i].p - q;
    // The same float arithmetic as nanoflann's L2_Simple_Adaptor.
    const float d2 = d.x * d.x + d.y * d.y + d.z * d.z;
    if (d2 < r2) out->push_back({static_cast<uint32_t>(i), d2});
  }
  sort_by_distance(out);
  if (out->size() > static_cast<size_t>(std::max(k, 0))) out->resize(static_cast<size_t>(k));
}

}  // namespace candela
