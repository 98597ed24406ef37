// FNV-1a (64 bit) over raw bytes: a cheap digest that two copies of the same data share exactly, for the
// checks that two states are the same bits (a run's source frame, the ranks' copies of a bed).
#pragma once
#include <cstddef>
#include <cstdint>

namespace tpd::numerics {

class Fnv1a {
 public:
  void mix(const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h_ = (h_ ^ b[k]) * 1099511628211ull;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace tpd::numerics
