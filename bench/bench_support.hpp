// bench/bench_support.hpp: fixtures and helpers shared by the benchmarks.
//
// The bonded cluster is a jittered cubic (square) lattice of polydisperse spheres. Bonds
// join lattice neighbours: every face neighbour, and each edge (diagonal) neighbour with
// probability p_diag, so that the mean coordination is Z = 2 D + 2 D (D - 1) p_diag
// (3D: 6 + 12 p, 2D: 4 + 4 p). The neighbour build walks the lattice once: O(N), unlike
// tests/beam_fixtures.hpp's O(N^2) pair search. Bonds come out in lattice (site) order,
// as a packer that sorts particles spatially would give them.
//
// After the bonds are created (stress-free), positions and orientations are perturbed by
// small random amounts, so that every bond is loaded and deform() runs its common path.
#pragma once

#include <beamdem/beamdem.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>
#if defined(_OPENMP)
#include <omp.h>
#endif

namespace beamdem::bench {

inline void set_threads(int n) {
#if defined(_OPENMP)
  omp_set_num_threads(n);
#else
  (void)n;
#endif
}

/// Lattice sites per side giving about `target_bonds` bonds at mean coordination Z.
inline int sites_per_side(int D, double target_bonds, double Z) {
  const double n = target_bonds / (Z / 2.0);  // bonds = N Z / 2
  return static_cast<int>(std::ceil(std::pow(n, 1.0 / D)));
}

/// Particles and bond pairs of the jittered lattice (see the header comment).
template <class Sp>
struct lattice {
  using S = typename Sp::scalar;
  static constexpr int D = Sp::dim;

  particles<Sp> p;
  std::vector<bond_pair> pairs;
  double h;

  lattice(int n, double h_, double rho, double p_diag, unsigned seed, double jitter = 0.1) : h(h_) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const int nz = D == 3 ? n : 1;
    p.resize(static_cast<index_t>(n) * n * nz);
    auto site = [&](int ix, int iy, int iz) { return static_cast<index_t>((static_cast<std::int64_t>(iz) * n + iy) * n + ix); };
    for (int iz = 0; iz < nz; ++iz)
      for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
          const double R = h * (0.4 + 0.08 * u(gen));  // polydisperse: R in [0.32, 0.48] h
          typename Sp::vector x;
          x(0) = static_cast<S>(h * (ix + jitter * u(gen)));
          x(1) = static_cast<S>(h * (iy + jitter * u(gen)));
          if constexpr (D == 3) x(2) = static_cast<S>(h * (iz + jitter * u(gen)));
          p.set(site(ix, iy, iz), x, static_cast<S>(R), static_cast<S>(rho));
        }
    // forward half of the neighbour stencil: faces first, then edge diagonals
    std::vector<std::array<int, 3>> faces, diags;
    if constexpr (D == 2) {
      faces = {{1, 0, 0}, {0, 1, 0}};
      diags = {{1, 1, 0}, {1, -1, 0}};
    } else {
      faces = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      diags = {{1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1}, {0, 1, 1}, {0, 1, -1}};
    }
    pairs.reserve(static_cast<std::size_t>(p.size()) * (faces.size() + diags.size()));
    auto inside = [&](int a, int m) { return a >= 0 && a < m; };
    for (int iz = 0; iz < nz; ++iz)
      for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix) {
          for (const auto& o : faces)
            if (inside(ix + o[0], n) && inside(iy + o[1], n) && inside(iz + o[2], nz))
              pairs.push_back({site(ix, iy, iz), site(ix + o[0], iy + o[1], iz + o[2])});
          for (const auto& o : diags)
            if (inside(ix + o[0], n) && inside(iy + o[1], n) && inside(iz + o[2], nz) && u01(gen) < p_diag)
              pairs.push_back({site(ix, iy, iz), site(ix + o[0], iy + o[1], iz + o[2])});
        }
  }

  /// Small random displacements (amplitude eps h) and rotations (amplitude eps rad).
  static void perturb(particles<Sp>& p, double h, double eps, unsigned seed) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (index_t i = 0; i < p.size(); ++i) {
      for (int d = 0; d < D; ++d) p.x(d, i) += static_cast<S>(eps * h * u(gen));
      if constexpr (D == 2) {
        p.q(0, i) += static_cast<S>(eps * u(gen));
      } else {
        Eigen::Vector3d axis(u(gen), u(gen), u(gen));
        axis.normalize();
        const Eigen::Quaternion<S> dq(Eigen::AngleAxis<S>(static_cast<S>(eps * u(gen)), axis.cast<S>()));
        p.set_orientation(i, (dq * p.orientation_of(i)).normalized());
      }
    }
  }
};

/// Parameters of every benchmark cluster: 1 mm spacing, glass-like density, a stiff beam.
struct cluster_params {
  double h = 1e-3;         // lattice spacing (m)
  double rho = 2500;       // density (kg/m^3)
  double E_mu = 1e9;       // beam Young's modulus (Pa)
  double r_mu = 0.5;       // dimensionless beam radius
  double p_diag = 0.125;   // diagonal-bond probability: Z = 7.5 (3D), 4.5 (2D)
  double eps = 1e-3;       // perturbation amplitude
  double target_bonds = 1e6;
};

template <class Sp>
double mean_coordination(const cluster_params& c) {
  return Sp::dim == 3 ? 6 + 12 * c.p_diag : 4 + 4 * c.p_diag;
}

/// Builds the lattice, bonds it into the bond_forces effect of scene `s` (which must
/// name bond_forces<cohesive_beam<Sp>>), then perturbs it and prepares the scene.
template <class Scene>
void build_cluster(Scene& s, const cluster_params& c = {}) {
  using Sp = typename Scene::space_type;
  using law = cohesive_beam<Sp>;
  const int n = sites_per_side(Sp::dim, c.target_bonds, mean_coordination<Sp>(c));
  lattice<Sp> lat(n, c.h, c.rho, c.p_diag, 12345u);
  s.p = std::move(lat.p);
  auto& bf = s.template get<bond_forces<law>>();
  bf.connect(s.p, lat.pairs);
  lattice<Sp>::perturb(s.p, c.h, c.eps, 678u);
  s.prepare();
}

// ------------------------------------------------------------- bytes per bond
//
// Compulsory traffic of one evaluation, STREAM convention (every array read or written
// once; write-allocate reads and cache misses from poor locality are not counted, so
// the figure is a lower bound on what DRAM sees). Per bond:
//   bond loop:  state, ends (2 index), load written
//   gather:     load read back, CSR entry (2 index)
// Per particle (divided by bonds per particle):
//   bond loop:  x, q read (each particle read once thanks to the lattice order)
//   gather:     offset (1 index), f and t read and written
template <class Sp>
struct traffic {
  using S = typename Sp::scalar;
  static constexpr double s = sizeof(S);
  static constexpr double D = Sp::dim, A = Sp::angular_dim, O = Sp::orientation_dim;
  using state = typename cohesive_beam<Sp>::state;

  static constexpr double per_bond_kernel() {
    return sizeof(state) + 2.0 * sizeof(index_t) + 2.0 * sizeof(bond_load<Sp>) + 2.0 * sizeof(index_t);
  }
  static constexpr double per_particle_kernel() { return (D + O) * s + sizeof(index_t) + 2 * (D + A) * s; }

  /// Kernel (bond loop + gather).
  static double kernel(double bonds, double parts) {
    return per_bond_kernel() + per_particle_kernel() * parts / bonds;
  }

  /// Full velocity Verlet step with bond_forces + rayleigh_damping (alpha, beta > 0):
  /// kernel, plus v and w read in the damped bond loop, plus per particle
  ///   kick + drift: read v w f t x q inv_mass inv_inertia, write v w x q
  ///   clear loads:  write f t
  ///   mass damping: read f t v w mass inertia, write f t
  ///   kick 2:       read v w f t x inv_mass inv_inertia, write v w
  static double full_step(double bonds, double parts) {
    const double vw = (D + A) * s, ft = (D + A) * s, xq = (D + O) * s, sc = s;
    const double per_particle = vw /* damped bond loop */ + (vw + ft + xq + 2 * sc + vw + xq) /* kick+drift */ +
                                ft /* clear */ + (ft + vw + 2 * sc + ft) /* damping */ +
                                (vw + ft + D * s + 2 * sc + vw) /* kick 2 */;
    return kernel(bonds, parts) + per_particle * parts / bonds;
  }
};

/// Reports the common counters: items_per_second = bond-steps/s, bytes_per_second,
/// bonds, particles, bytes_per_bond, threads.
inline void report(benchmark::State& st, double bonds, double parts, double bytes_per_bond, int threads) {
  const auto it = static_cast<std::int64_t>(st.iterations());
  st.SetItemsProcessed(it * static_cast<std::int64_t>(bonds));
  st.SetBytesProcessed(static_cast<std::int64_t>(static_cast<double>(it) * bonds * bytes_per_bond));
  st.counters["bonds"] = bonds;
  st.counters["particles"] = parts;
  st.counters["bytes_per_bond"] = bytes_per_bond;
  st.counters["omp_threads"] = threads;
}

/// Registers fn(state, threads) as "<name>/threads:1" and "<name>/threads:2", real time.
template <class Fn>
void register_threads(const std::string& name, Fn fn, std::initializer_list<int> threads = {1, 2}) {
  for (int t : threads) {
    const std::string full = name + "/threads:" + std::to_string(t);
    benchmark::RegisterBenchmark(full.c_str(), [fn, t](benchmark::State& st) {
      set_threads(t);
      fn(st, t);
    })->UseRealTime()->Unit(benchmark::kMillisecond);
  }
}

}  // namespace beamdem::bench
