// beamdem/detail/fnv1a.hpp: the 64-bit FNV-1a hash that guards the binary files
// (io/packing_file.hpp, io/checkpoint.hpp) against truncation and corruption.
#pragma once

#include <cstddef>
#include <cstdint>

namespace beamdem::detail {

inline std::uint64_t fnv1a(const unsigned char* p, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ull;
  return h;
}

}  // namespace beamdem::detail
