// beamdem/scenes/memory_estimate.hpp: the peak memory of a diametral compression run,
// estimated before anything is allocated, and the machine's memory to compare it with.
//
// The estimate is a fit of measured peaks (resident set size of the main job, double,
// default packings: Z 5 in 2D, 7.5 in 3D; docs/performance.md, "Memory"):
//   fixed:                10 MB;
//   per particle packed:  0.65 kB in 2D, 1.45 kB in 3D (particles, bonds, scene, halo);
//                         FIRE needs nothing more;
//   direct solver:        0.65 kB per particle of the body (the tangent and its numbering)
//                         and 14 bytes per nonzero of the sparse factor, whose count grows
//                         as 14 N log2 N in 2D (the fill of a planar lattice under a
//                         nested-dissection-like ordering) and as 29.5 N^1.5 in 3D;
//                         with an iterative backend (factor_free: CG with algebraic
//                         multigrid, solvers/petsc.hpp) no factor but the tangent, its
//                         copy in the backend and the multigrid hierarchy, 3 kB (2D) and
//                         15.5 kB (3D) per particle of the body (measured with GAMG at
//                         100,000 discs and at 20,000 and 100,000 spheres),
// with N the particles of the body (a drilled hole packs the whole tablet first, N / (1 -
// lambda^2) particles, then removes the hole's). It matched the measured peaks within 15 %
// from 5,000 to 1,000,000 particles; float runs take less. A run whose estimate exceeds
// the memory it may use is refused before packing, with the estimate in the message: an
// out-of-memory after minutes of packing ends as a bare std::bad_alloc.
#pragma once

#include <beamdem/core/error.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace beamdem {

/// The estimate's parts (bytes).
struct memory_estimate {
  double particles = 0;  ///< packing, bonds, scene, halo: 10 MB + a per-dimension cost per packed particle
  double factor = 0;     ///< direct solver: the sparse factor, the tangent and its numbering
  double total() const { return particles + factor; }
};

/// Peak memory of a run of dimension D: `packed` particles packed, `solved` particles in
/// the body, with the direct solver (factor) or FIRE (no factor).
template <int D>
memory_estimate estimate_memory(double packed, double solved, bool direct, bool factor_free = false) {
  static_assert(D == 2 || D == 3);
  if (!(packed >= 0 && solved >= 0))
    detail::refuse("estimate_memory: particle counts ", packed, " and ", solved, " must be >= 0");
  memory_estimate m;
  m.particles = 10e6 + (D == 2 ? 0.65e3 : 1.45e3) * packed;
  if (direct && factor_free) {
    m.factor = (D == 2 ? 3e3 : 15.5e3) * solved;
  } else if (direct && solved > 1) {
    const double nnz = D == 2 ? 14 * solved * std::log2(solved) : 29.5 * std::pow(solved, 1.5);
    m.factor = 0.65e3 * solved + 14 * nnz;
  }
  return m;
}

/// The memory this process may use (bytes): the physical memory, or the cgroup limit
/// where one is set and smaller; 0 when neither can be read.
inline double available_memory() {
  double bytes = 0;
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) bytes = double(pages) * double(page);
#endif
  std::ifstream in("/sys/fs/cgroup/memory.max");  // cgroup v2: a number, or "max"
  std::string v;
  if (in >> v && !v.empty() && v.find_first_not_of("0123456789") == std::string::npos) {
    const double limit = std::stod(v);
    if (limit > 0 && (bytes == 0 || limit < bytes)) bytes = limit;
  }
  return bytes;
}

/// The peak resident memory of this process so far (bytes; 0 where it cannot be read).
inline double peak_memory() {
#if defined(__linux__)
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) == 0) return double(u.ru_maxrss) * 1024;  // kB on Linux
#endif
  return 0;
}

/// Refuses a run whose estimate exceeds `limit` bytes (0: available_memory()).
inline void require_memory(const std::string& what, const memory_estimate& m, double limit) {
  if (!(limit >= 0)) detail::refuse(what, ": memory_limit = ", limit, " bytes must be >= 0 (0: the machine's memory)");
  const double have = limit > 0 ? limit : available_memory();
  if (have > 0 && m.total() > have) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.3g GB (particles %.3g GB, direct factor %.3g GB)", m.total() / 1e9,
                  m.particles / 1e9, m.factor / 1e9);
    detail::refuse(what, ": the run needs about ", buf, " but ", have / 1e9, " GB are available",
                 limit > 0 ? " (memory_limit)" : " (this machine)",
                 m.factor > m.particles ? ": use fewer particles, or the fire solver, whose memory is O(N)"
                                        : ": use fewer particles");
  }
}

}  // namespace beamdem
