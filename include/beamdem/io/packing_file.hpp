// beamdem/io/packing_file.hpp: save and load a packing (particles and bond pairs).
//
// Binary format, version 1, little-endian:
//   "BMDMPACK"  8 bytes magic
//   u32 version = 1, u32 D, u32 bytes per scalar (4 or 8), u32 zero
//   u64 particles N, u64 bonds M
//   x      D * N scalars (particle after particle)
//   radius N scalars, mass N scalars, inertia N scalars
//   flags  N bytes (bit 0: translation prescribed, inv_mass = 0; bit 1: rotation prescribed)
//   group  N i32
//   bonds  2 * M i32 (i, j)
//   u64 FNV-1a hash of every preceding byte
// Velocities, orientations and loads are not stored: a packing is at rest. The round
// trip is exact (mass and inertia are stored, not recomputed from a density).
// load_packing reads the whole file and checks size, magic, version, dimension, scalar
// type, hash and contents before building anything, so a failure leaves nothing behind.
// Contents (checked on load and on save, with the field, the particle and the value in
// the message): every coordinate finite with |x| <= packing_max_coordinate (1e6 m), radius
// in (0, packing_max_radius = 1e3 m], mass and inertia finite and > 0, flags using bits 0
// and 1 only, bonds (i, j) in range with i != j and no pair twice (either order). The
// limits are far beyond any specimen; they keep squared distances and cell counts finite
// in float, so a corrupt value that passes the hash cannot reach the physics.
//
// Text export (write_packing_text): a commented header, one particle per line
// "x y [z] radius mass group", then one bond per line "i j", in full precision.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/detail/fnv1a.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace beamdem {

static_assert(std::endian::native == std::endian::little,
              "beamdem/io/packing_file.hpp: the packing file format is little-endian; add byte swaps for this host");

inline constexpr std::uint32_t packing_file_version = 1;
inline constexpr double packing_max_coordinate = 1e6;  ///< |x| limit of a stored coordinate (m)
inline constexpr double packing_max_radius = 1e3;      ///< largest stored radius (m)

template <Space Sp>
struct packing_data {
  ::beamdem::particles<Sp> particles;  // qualified: the member reuses the type's name
  std::vector<bond_pair> bonds;
};

namespace detail {

struct byte_writer {
  std::vector<unsigned char> buf;
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    buf.insert(buf.end(), p, p + sizeof(T));
  }
  void put_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + n);
  }
};

struct byte_reader {
  const unsigned char* p;
  std::size_t n, at = 0;
  const std::string& path;
  template <class T>
  T get() {
    T v;
    get_bytes(&v, sizeof(T));
    return v;
  }
  void get_bytes(void* out, std::size_t k) {
    if (k > n - at) fail("load_packing: ", path, " is truncated (needs ", at + k, " bytes, has ", n, ")");
    std::memcpy(out, p + at, k);
    at += k;
  }
};

/// Checks one particle's stored fields; `where` starts the message ("load_packing: <path>
/// is corrupt:" or "save_packing:").
template <class S, class X>
void check_packing_particle(const std::string& where, index_t i, const X& x, S R, S m, S I) {
  static const char* const axis[3] = {"x", "y", "z"};
  // isfinite before the ordered comparisons: a NaN in one raises FE_INVALID, which the
  // sanitizer preset traps (BEAMDEM_FPE_TRAPS)
  for (int d = 0; d < int(x.size()); ++d)
    if (!(std::isfinite(double(x(d))) && std::abs(double(x(d))) <= packing_max_coordinate))
      fail(where, " particle ", i, " position ", axis[d], " = ", x(d), " m must be finite with |", axis[d], "| <= ",
           packing_max_coordinate, " m");
  if (!(std::isfinite(double(R)) && R > S(0) && double(R) <= packing_max_radius))
    fail(where, " particle ", i, " radius = ", R, " m must lie in (0, ", packing_max_radius, "] m");
  if (!(std::isfinite(double(m)) && m > S(0))) fail(where, " particle ", i, " mass = ", m, " kg must be finite and > 0");
  if (!(std::isfinite(double(I)) && I > S(0)))
    fail(where, " particle ", i, " inertia = ", I, " kg m^2 must be finite and > 0");
}

/// Checks a bond list over n particles: ends in range, distinct, no pair twice.
inline void check_packing_bonds(const std::string& where, const std::vector<bond_pair>& bonds, std::int64_t n) {
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const auto& b = bonds[k];
    if (b[0] < 0 || b[0] >= n || b[1] < 0 || b[1] >= n || b[0] == b[1])
      fail(where, " bond ", k, " (", b[0], ", ", b[1], ") must join two different particles of [0, ", n, ")");
  }
  const auto dup = find_duplicate_pair(bonds);
  if (dup[0] >= 0)
    fail(where, " bond ", dup[1], " (", bonds[std::size_t(dup[1])][0], ", ", bonds[std::size_t(dup[1])][1],
         ") repeats bond ", dup[0], " (", bonds[std::size_t(dup[0])][0], ", ", bonds[std::size_t(dup[0])][1],
         "): each pair may be bonded once");
}

}  // namespace detail

/// Writes p and the bond pairs to `path` (binary format above). The file is written to
/// `path.tmp` and renamed, so a crash never leaves a half-written packing under `path`.
template <Space Sp>
void save_packing(const std::string& path, const particles<Sp>& p, const std::vector<bond_pair>& bonds) {
  using S = typename Sp::scalar;
  constexpr int D = Sp::dim;
  const index_t n = p.size();
  for (index_t i = 0; i < n; ++i) detail::check_packing_particle<S>("save_packing:", i, p.x.col(i), p.radius(i), p.mass(i), p.inertia(i));
  detail::check_packing_bonds("save_packing:", bonds, n);
  detail::byte_writer w;
  w.put_bytes("BMDMPACK", 8);
  w.put(packing_file_version);
  w.put(std::uint32_t(D));
  w.put(std::uint32_t(sizeof(S)));
  w.put(std::uint32_t(0));
  w.put(std::uint64_t(n));
  w.put(std::uint64_t(bonds.size()));
  for (index_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) w.put(S(p.x(d, i)));
  for (index_t i = 0; i < n; ++i) w.put(S(p.radius(i)));
  for (index_t i = 0; i < n; ++i) w.put(S(p.mass(i)));
  for (index_t i = 0; i < n; ++i) w.put(S(p.inertia(i)));
  for (index_t i = 0; i < n; ++i)
    w.put(std::uint8_t((p.inv_mass(i) == S(0) ? 1 : 0) | (p.inv_inertia(i) == S(0) ? 2 : 0)));
  for (index_t i = 0; i < n; ++i) w.put(std::int32_t(p.group[static_cast<std::size_t>(i)]));
  for (const auto& b : bonds) w.put(std::int32_t(b[0])), w.put(std::int32_t(b[1]));
  w.put(detail::fnv1a(w.buf.data(), w.buf.size()));
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) detail::fail("save_packing: cannot open ", tmp, " for writing");
    f.write(reinterpret_cast<const char*>(w.buf.data()), static_cast<std::streamsize>(w.buf.size()));
    if (!f) detail::fail("save_packing: writing ", tmp, " failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) detail::fail("save_packing: cannot rename ", tmp, " to ", path, ": ", ec.message());
}

/// Reads a packing written by save_packing for the same space<D, S>. Throws
/// beamdem::error for a missing, truncated, corrupt, wrong-version or wrong-type file.
template <Space Sp>
packing_data<Sp> load_packing(const std::string& path) {
  using S = typename Sp::scalar;
  constexpr int D = Sp::dim;
  std::ifstream f(path, std::ios::binary);
  if (!f) detail::fail("load_packing: cannot open ", path);
  const std::vector<unsigned char> buf((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  detail::byte_reader r{buf.data(), buf.size(), 0, path};
  char magic[8];
  r.get_bytes(magic, 8);
  if (std::memcmp(magic, "BMDMPACK", 8) != 0) detail::fail("load_packing: ", path, " is not a beamdem packing file (bad magic)");
  const auto version = r.get<std::uint32_t>();
  if (version != packing_file_version)
    detail::fail("load_packing: ", path, " has format version ", version, "; this beamdem reads version ", packing_file_version);
  const auto dim = r.get<std::uint32_t>(), bytes = r.get<std::uint32_t>();
  r.get<std::uint32_t>();
  if (dim != std::uint32_t(D)) detail::fail("load_packing: ", path, " holds a ", dim, "D packing; expected ", D, "D");
  if (bytes != sizeof(S))
    detail::fail("load_packing: ", path, " stores ", bytes, "-byte scalars; this space<D, S> has ", sizeof(S), "-byte scalars");
  const auto n = r.get<std::uint64_t>(), m = r.get<std::uint64_t>();
  constexpr std::uint64_t imax = std::uint64_t(std::numeric_limits<index_t>::max());
  if (n > imax || m > imax) detail::fail("load_packing: ", path, " is corrupt (counts ", n, " particles, ", m, " bonds)");
  const std::uint64_t expect = r.at + n * (D * sizeof(S) + 3 * sizeof(S) + 1 + 4) + m * 8 + 8;
  if (buf.size() != expect)
    detail::fail("load_packing: ", path, " has ", buf.size(), " bytes; its header announces ", expect,
                 " (truncated or corrupt)");
  std::uint64_t stored;
  std::memcpy(&stored, buf.data() + buf.size() - 8, 8);
  if (stored != detail::fnv1a(buf.data(), buf.size() - 8))
    detail::fail("load_packing: ", path, " is corrupt (checksum mismatch)");

  packing_data<Sp> out;  // temporaries: the caller sees it only if everything checks out
  auto& p = out.particles;
  const index_t N = static_cast<index_t>(n);
  p.resize(N);
  for (index_t i = 0; i < N; ++i)
    for (int d = 0; d < D; ++d) p.x(d, i) = r.get<S>();
  for (index_t i = 0; i < N; ++i) p.radius(i) = r.get<S>();
  for (index_t i = 0; i < N; ++i) p.mass(i) = r.get<S>();
  for (index_t i = 0; i < N; ++i) p.inertia(i) = r.get<S>();
  const std::string corrupt = "load_packing: " + path + " is corrupt:";
  for (index_t i = 0; i < N; ++i) {
    const auto fl = r.get<std::uint8_t>();
    detail::check_packing_particle<S>(corrupt, i, p.x.col(i), p.radius(i), p.mass(i), p.inertia(i));
    if (fl & ~std::uint8_t(3))
      detail::fail(corrupt, " particle ", i, " flags = ", int(fl), " has bits other than 1 (translation prescribed) and 2 "
                   "(rotation prescribed)");
    p.inv_mass(i) = (fl & 1) ? S(0) : S(1) / p.mass(i);
    p.inv_inertia(i) = (fl & 2) ? S(0) : S(1) / p.inertia(i);
  }
  for (index_t i = 0; i < N; ++i) p.group[static_cast<std::size_t>(i)] = r.get<std::int32_t>();
  p.v.setZero();
  p.f.setZero();
  p.w.setZero();
  p.t.setZero();
  for (index_t i = 0; i < N; ++i) p.set_orientation(i, particles<Sp>::identity());
  out.bonds.resize(static_cast<std::size_t>(m));
  for (auto& b : out.bonds) {
    b[0] = r.get<std::int32_t>();
    b[1] = r.get<std::int32_t>();
  }
  detail::check_packing_bonds(corrupt, out.bonds, N);
  return out;
}

/// Text export for other tools (see the file comment). Not read back by beamdem.
template <Space Sp>
void write_packing_text(const std::string& path, const particles<Sp>& p, const std::vector<bond_pair>& bonds) {
  using S = typename Sp::scalar;
  constexpr int D = Sp::dim;
  std::ofstream f(path);
  if (!f) detail::fail("write_packing_text: cannot open ", path, " for writing");
  f.precision(std::numeric_limits<S>::max_digits10);
  f << "# beamdem packing text export, format 1\n# dim " << D << " particles " << p.size() << " bonds " << bonds.size()
    << "\n# particles: " << (D == 3 ? "x y z" : "x y") << " radius mass group (SI units)\n";
  for (index_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < D; ++d) f << p.x(d, i) << ' ';
    f << p.radius(i) << ' ' << p.mass(i) << ' ' << p.group[static_cast<std::size_t>(i)] << '\n';
  }
  f << "# bonds: i j (0-based particle indices)\n";
  for (const auto& b : bonds) f << b[0] << ' ' << b[1] << '\n';
  if (!f) detail::fail("write_packing_text: writing ", path, " failed");
}

}  // namespace beamdem
