#pragma once
// Resizing a vector of elements that own heap storage (support phases, half planes) without
// losing that storage: elements cut off are parked in `spare` and taken back when the vector
// grows again, so a per-tick rebuild allocates nothing once both have reached their largest
// size (std::vector::resize would destroy the cut-off elements and allocate anew next tick).
#include <cstddef>
#include <utility>
#include <vector>

namespace stride::motion {

template <class T>
void resizeKeepingStorage(std::vector<T>& v, std::vector<T>& spare, std::size_t n) {
  while (v.size() > n) {
    spare.push_back(std::move(v.back()));
    v.pop_back();
  }
  while (v.size() < n) {
    if (spare.empty()) {
      v.emplace_back();
    } else {
      v.push_back(std::move(spare.back()));
      spare.pop_back();
    }
  }
}

}  // namespace stride::motion
