// beamdem/io/vtk.hpp: particles and bonds as a legacy VTK PolyData file (ParaView,
// VisIt): one vertex per particle with point data radius, Z (bonds of the particle) and
// group; one line per bond. In ParaView: Glyph filter, glyph type Sphere, scale array
// "radius", scale factor 2 (the glyph's default diameter is 1), to see the spheres.
// 2D packings get z = 0. Binary (the default) is big-endian, as the format requires.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>

#include <bit>
#include <cstdint>
#include <cstring>
#include <utility>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace beamdem {

namespace detail {

template <class T>
void vtk_put(std::ofstream& f, T v, bool binary) {
  if (!binary) {
    f << v << ' ';
    return;
  }
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::little)
    for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(b[k], b[sizeof(T) - 1 - k]);
  f.write(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace detail

struct vtk_options {
  bool binary = true;
};

/// Writes the particles (and bonds, may be empty) of p to `path` (.vtk).
template <Space Sp>
void write_vtk(const std::string& path, const particles<Sp>& p, const std::vector<bond_pair>& bonds = {},
               const vtk_options& opt = {}) {
  constexpr int D = Sp::dim;
  const index_t n = p.size();
  const bool bin = opt.binary;
  std::ofstream f(path, std::ios::binary);
  if (!f) detail::fail("write_vtk: cannot open ", path, " for writing");
  f.precision(std::numeric_limits<double>::max_digits10);
  std::vector<std::int32_t> Z(static_cast<std::size_t>(n), 0);
  for (const auto& b : bonds) {
    require_index("write_vtk bond end", b[0], n);
    require_index("write_vtk bond end", b[1], n);
    ++Z[b[0]], ++Z[b[1]];
  }
  f << "# vtk DataFile Version 3.0\nbeamdem packing: " << n << " particles, " << bonds.size() << " bonds\n"
    << (bin ? "BINARY" : "ASCII") << "\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  for (index_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) detail::vtk_put<double>(f, d < D ? double(p.x(d, i)) : 0.0, bin);
  f << "\nVERTICES " << n << ' ' << 2 * std::int64_t(n) << '\n';
  for (index_t i = 0; i < n; ++i) detail::vtk_put<std::int32_t>(f, 1, bin), detail::vtk_put<std::int32_t>(f, i, bin);
  if (!bonds.empty()) {
    f << "\nLINES " << bonds.size() << ' ' << 3 * bonds.size() << '\n';
    for (const auto& b : bonds)
      detail::vtk_put<std::int32_t>(f, 2, bin), detail::vtk_put<std::int32_t>(f, b[0], bin),
          detail::vtk_put<std::int32_t>(f, b[1], bin);
  }
  f << "\nPOINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (index_t i = 0; i < n; ++i) detail::vtk_put<double>(f, double(p.radius(i)), bin);
  f << "\nSCALARS Z int 1\nLOOKUP_TABLE default\n";
  for (index_t i = 0; i < n; ++i) detail::vtk_put<std::int32_t>(f, Z[i], bin);
  f << "\nSCALARS group int 1\nLOOKUP_TABLE default\n";
  for (index_t i = 0; i < n; ++i) detail::vtk_put<std::int32_t>(f, p.group[static_cast<std::size_t>(i)], bin);
  f << '\n';
  if (!f) detail::fail("write_vtk: writing ", path, " failed");
}

}  // namespace beamdem
