// beamdem/io/vtp.hpp: particles and bonds as a VTK XML PolyData file (.vtp) for ParaView,
// VTK's Python reader and VisIt. One point per particle (z = 0 in 2D), one line cell per
// bond (i, j). Every array goes to the appended section as raw binary with a UInt64 byte
// count in front (header_type="UInt64", in the machine's byte order, which the file
// declares); with zlib compression each array is split into 32 KiB blocks (VTK's
// vtkZLibDataCompressor layout).
//
//   beamdem::io::vtp_writer<space<3, double>> w;
//   w.points(p, p_ref);                  // id, radius, group, velocity, displacement = x - x_ref
//   w.point_tensor("zhou_stress", sigma, beamdem::io::with_principal);
//   w.bonds(pairs).cell_scalar("broken", broken);
//   w.field("time", t).field("step", k);
//   w.write("out/snapshot.vtp");         // atomic: written as .tmp, then renamed
//
// Conventions (docs/outputs.md): vectors have 3 components (z = 0 in 2D); a tensor is
// written as VTK's 9-component row-major tensor (xx xy xz yx yy yz zx zy zz), which
// ParaView shows as a tensor; a 2D tensor has its zz, xz, yz (and zx, zy) entries set
// to 0: the 2D model carries no out-of-plane stress. Principal values are written as
// `<name>_principal`, D components in decreasing order (sigma_1 >= sigma_2 [>= sigma_3]).
// Particles get no vertex cells, so the cells are exactly the bonds and cell data is
// per bond; show particles with ParaView's Point Gaussian or Glyph (scale by radius).
//
// Compression needs zlib: define BEAMDEM_WITH_ZLIB and link ZLIB::ZLIB. Without it,
// vtp_options::compress = true is an error (the library takes no mandatory dependency).
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/io/atomic_file.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <bit>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ranges>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(BEAMDEM_WITH_ZLIB)
#include <zlib.h>
#endif

namespace beamdem::io {

/// Tag: point_tensor(name, tensors, with_principal) also writes the principal values.
struct with_principal_t {};
inline constexpr with_principal_t with_principal{};

struct vtp_options {
  bool compress = false;  ///< zlib blocks (needs BEAMDEM_WITH_ZLIB)
  int level = 6;          ///< zlib level, 1 (fast) .. 9 (small)
};

/// True when this translation unit was built with zlib (BEAMDEM_WITH_ZLIB).
inline constexpr bool vtp_zlib_available =
#if defined(BEAMDEM_WITH_ZLIB)
    true;
#else
    false;
#endif

namespace detail {

/// One data array, already in its on-disk element type and layout.
struct vtp_array {
  std::string name;
  const char* type = "Float64";  ///< VTK type name
  int components = 1;
  std::size_t tuples = 0;
  std::vector<unsigned char> bytes;
};

template <class T>
constexpr const char* vtk_type_name() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  else if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
  else static_assert(sizeof(T) == 0, "beamdem::io::vtp_writer: no VTK type for this element type");
}

template <class T>
vtp_array make_array(std::string name, int components, const std::vector<T>& v) {
  vtp_array a;
  a.name = std::move(name);
  a.type = vtk_type_name<T>();
  a.components = components;
  a.tuples = v.size() / static_cast<std::size_t>(components);
  a.bytes.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

/// Names go into XML attributes; refuse the characters that would need escaping.
inline void check_name(const char* who, const std::string& name) {
  if (name.empty()) beamdem::detail::fail(who, ": an array name must not be empty");
  if (name.find_first_of("<>&\"'\n") != std::string::npos)
    beamdem::detail::fail(who, ": array name '", name, "' must not contain < > & \" ' or a newline");
}

/// Elements of a scalar input: a sized range of arithmetic values (std::vector, Eigen 1D).
template <class R>
concept scalar_range = std::ranges::sized_range<const R&> && std::is_arithmetic_v<std::ranges::range_value_t<const R&>>;

template <class R>
vtp_array scalar_array(const char* who, std::string name, const R& r) {
  check_name(who, name);
  using T = std::ranges::range_value_t<const R&>;
  if constexpr (std::is_same_v<T, bool>) {
    std::vector<std::uint8_t> v;
    for (const bool x : r) v.push_back(x ? 1 : 0);
    return make_array(std::move(name), 1, v);
  } else if constexpr (std::is_integral_v<T>) {
    std::vector<std::int32_t> v;
    for (const T x : r) {
      if (std::cmp_less(x, std::numeric_limits<std::int32_t>::min()) || std::cmp_greater(x, std::numeric_limits<std::int32_t>::max()))
        beamdem::detail::fail(who, ": value ", x, " of integer array '", name, "' does not fit Int32");
      v.push_back(static_cast<std::int32_t>(x));
    }
    return make_array(std::move(name), 1, v);
  } else {
    std::vector<double> v;
    v.reserve(std::ranges::size(r));
    for (const T x : r) v.push_back(static_cast<double>(x));
    return make_array(std::move(name), 1, v);
  }
}

/// Vectors as 3 components (z = 0 in 2D): a D x n Eigen matrix (p.v) or a sized range of
/// D-vectors (std::vector<Eigen::Matrix<T, D, 1>>).
template <int D, class V>
vtp_array vector_array(const char* who, std::string name, const V& in) {
  check_name(who, name);
  std::vector<double> v;
  auto put = [&](const auto& x) {
    for (int d = 0; d < 3; ++d) v.push_back(d < D ? static_cast<double>(x(d)) : 0.0);
  };
  if constexpr (std::is_base_of_v<Eigen::EigenBase<V>, V>) {
    if (in.rows() != D) beamdem::detail::fail(who, ": vector array '", name, "' has ", in.rows(), " rows, the space has D = ", D);
    for (Eigen::Index i = 0; i < in.cols(); ++i) put(in.col(i));
  } else {
    for (const auto& x : in) {
      static_assert(std::decay_t<decltype(x)>::RowsAtCompileTime == D,
                    "beamdem::io::vtp_writer: a vector array needs D-component vectors of the writer's space");
      put(x);
    }
  }
  return make_array(std::move(name), 3, v);
}

/// Appends the on-disk block of one array: raw (UInt64 byte count, bytes) or zlib
/// (UInt64 header [blocks, block size, last partial block size, compressed sizes...],
/// then the compressed blocks).
inline void append_block(std::string& out, const vtp_array& a, const vtp_options& opt, const std::string& path) {
  auto put64 = [&](std::uint64_t x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); };
  if (!opt.compress) {
    put64(a.bytes.size());
    out.append(reinterpret_cast<const char*>(a.bytes.data()), a.bytes.size());
    return;
  }
#if defined(BEAMDEM_WITH_ZLIB)
  constexpr std::size_t block = 32768;
  const std::size_t n = a.bytes.size(), blocks = (n + block - 1) / block;
  std::vector<std::uint64_t> sizes;
  std::string data;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t len = std::min(block, n - b * block);
    uLongf clen = compressBound(static_cast<uLong>(len));
    std::string buf(clen, '\0');
    if (compress2(reinterpret_cast<Bytef*>(buf.data()), &clen, a.bytes.data() + b * block, static_cast<uLong>(len), opt.level) != Z_OK)
      beamdem::detail::fail("vtp_writer: zlib failed on array '", a.name, "' of ", path);
    data.append(buf.data(), clen);
    sizes.push_back(clen);
  }
  put64(blocks);
  put64(block);
  put64(n % block);
  for (const auto s : sizes) put64(s);
  out += data;
#else
  (void)a;
  beamdem::detail::fail("vtp_writer: compression of ", path, " needs zlib: build with BEAMDEM_WITH_ZLIB and link ZLIB::ZLIB");
#endif
}

}  // namespace detail

/// Collects particles, bonds and their arrays, then writes one .vtp file. Arrays are
/// copied when added, so the inputs may change afterwards; sizes are checked by write().
template <Space Sp>
class vtp_writer {
public:
  using space_type = Sp;
  using scalar = typename Sp::scalar;
  static constexpr int D = Sp::dim;

  /// Positions, and point data id, radius, group, velocity (m/s).
  vtp_writer& points(const particles<Sp>& p) {
    n_points_ = p.size();
    positions_ = detail::vector_array<D>("vtp_writer", "Points", p.x);
    std::vector<std::int32_t> id(static_cast<std::size_t>(n_points_));
    for (index_t i = 0; i < n_points_; ++i) id[static_cast<std::size_t>(i)] = i;
    set(point_, detail::make_array("id", 1, id));
    set(point_, detail::scalar_array("vtp_writer", "radius", p.radius));
    set(point_, detail::scalar_array("vtp_writer", "group", p.group));
    return point_vector("velocity", p.v);
  }

  /// As points(p), plus the displacement p.x - reference.x (m) from a reference state
  /// (e.g. the packing before loading) with the same particles.
  vtp_writer& points(const particles<Sp>& p, const particles<Sp>& reference) {
    if (reference.size() != p.size())
      beamdem::detail::fail("vtp_writer::points: reference has ", reference.size(), " particles, the state has ", p.size());
    points(p);
    return point_vector("displacement", (p.x - reference.x).eval());
  }

  /// Bond lines (i, j): the cells of the file, in this order.
  vtp_writer& bonds(const std::vector<bond_pair>& pairs) {
    connectivity_.clear();
    offsets_.clear();
    for (const auto& b : pairs) {
      connectivity_.push_back(b[0]), connectivity_.push_back(b[1]);
      offsets_.push_back(static_cast<std::int64_t>(connectivity_.size()));
    }
    return *this;
  }

  /// A per-particle scalar; integral values are written as Int32, bool as UInt8,
  /// floating point as Float64.
  template <detail::scalar_range R>
  vtp_writer& point_scalar(std::string name, const R& values) {
    return set(point_, detail::scalar_array("vtp_writer::point_scalar", std::move(name), values));
  }
  /// A per-particle vector: a D x n Eigen matrix or a range of D-vectors.
  template <class V>
  vtp_writer& point_vector(std::string name, const V& vectors) {
    return set(point_, detail::vector_array<D>("vtp_writer::point_vector", std::move(name), vectors), &vectors_name_);
  }
  /// A per-particle symmetric D x D tensor as a 9-component VTK tensor (zero-padded in 2D).
  template <class T>
  vtp_writer& point_tensor(std::string name, const std::vector<T>& tensors) {
    detail::check_name("vtp_writer::point_tensor", name);
    std::vector<double> v;
    v.reserve(9 * tensors.size());
    for (const auto& m : tensors) {
      static_assert(T::RowsAtCompileTime == D && T::ColsAtCompileTime == D,
                    "beamdem::io::vtp_writer::point_tensor: tensors must be D x D for the writer's space");
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) v.push_back(r < D && c < D ? static_cast<double>(m(r, c)) : 0.0);
    }
    return set(point_, detail::make_array(std::move(name), 9, v), &tensors_name_);
  }
  /// As above, plus `<name>_principal`: the D eigenvalues of the symmetric part, largest first.
  template <class T>
  vtp_writer& point_tensor(std::string name, const std::vector<T>& tensors, with_principal_t) {
    std::vector<double> v;
    v.reserve(D * tensors.size());
    for (const auto& m : tensors) {
      const Eigen::Matrix<double, D, D> a = m.template cast<double>();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> es((a + a.transpose()) / 2, Eigen::EigenvaluesOnly);
      for (int k = D - 1; k >= 0; --k) v.push_back(es.eigenvalues()(k));  // ascending -> decreasing
    }
    point_tensor(name, tensors);
    return set(point_, detail::make_array(name + "_principal", D, v));
  }

  /// A per-bond scalar (same element types as point_scalar).
  template <detail::scalar_range R>
  vtp_writer& cell_scalar(std::string name, const R& values) {
    return set(cell_, detail::scalar_array("vtp_writer::cell_scalar", std::move(name), values));
  }
  /// A per-bond vector (3D moments, forces in the bond frame): as point_vector.
  template <class V>
  vtp_writer& cell_vector(std::string name, const V& vectors) {
    return set(cell_, detail::vector_array<D>("vtp_writer::cell_vector", std::move(name), vectors));
  }

  /// A single value for the whole file (time in s, load in N, step): integral values
  /// as Int64, floating point as Float64.
  template <class T>
    requires std::is_arithmetic_v<T>
  vtp_writer& field(std::string name, T value) {
    detail::check_name("vtp_writer::field", name);
    if constexpr (std::is_integral_v<T>)
      return set(field_, detail::make_array(std::move(name), 1, std::vector<std::int64_t>{static_cast<std::int64_t>(value)}));
    else
      return set(field_, detail::make_array(std::move(name), 1, std::vector<double>{static_cast<double>(value)}));
  }

  index_t point_count() const { return n_points_; }
  index_t bond_count() const { return static_cast<index_t>(offsets_.size()); }

  /// The file's bytes; `path` only names the file in error messages.
  std::string str(const vtp_options& opt = {}, const std::string& path = "(vtp)") const {
    check(path, opt);
    const std::int64_t n_lines = static_cast<std::int64_t>(offsets_.size());
    std::ostringstream x;
    std::string app;
    auto tag = [&](const detail::vtp_array& a, const char* indent, bool tuples) {
      x << indent << "<DataArray type=\"" << a.type << "\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components << '"';
      if (tuples) x << " NumberOfTuples=\"" << a.tuples << '"';
      x << " format=\"appended\" offset=\"" << app.size() << "\"/>\n";
      detail::append_block(app, a, opt, path);
    };
    x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\""
      << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian") << "\" header_type=\"UInt64\"";
    if (opt.compress) x << " compressor=\"vtkZLibDataCompressor\"";
    x << ">\n  <PolyData>\n";
    if (!field_.empty()) {
      x << "    <FieldData>\n";
      for (const auto& a : field_) tag(a, "      ", true);
      x << "    </FieldData>\n";
    }
    x << "    <Piece NumberOfPoints=\"" << n_points_ << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << n_lines
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <PointData";
    if (std::ranges::any_of(point_, [](const auto& a) { return a.name == "radius"; })) x << " Scalars=\"radius\"";
    if (!vectors_name_.empty()) x << " Vectors=\"" << vectors_name_ << '"';
    if (!tensors_name_.empty()) x << " Tensors=\"" << tensors_name_ << '"';
    x << ">\n";
    for (const auto& a : point_) tag(a, "        ", false);
    x << "      </PointData>\n      <CellData>\n";
    for (const auto& a : cell_) tag(a, "        ", false);
    x << "      </CellData>\n      <Points>\n";
    tag(positions_.name.empty() ? detail::make_array("Points", 3, std::vector<double>{}) : positions_, "        ", false);
    x << "      </Points>\n";
    if (n_lines > 0) {
      x << "      <Lines>\n";
      tag(detail::make_array("connectivity", 1, connectivity_), "        ", false);
      tag(detail::make_array("offsets", 1, offsets_), "        ", false);
      x << "      </Lines>\n";
    }
    x << "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
    std::string out = x.str();
    out += app;
    out += "\n  </AppendedData>\n</VTKFile>\n";
    return out;
  }

  /// Writes the file atomically (`path`.tmp, then rename); errors name the path.
  void write(const std::string& path, const vtp_options& opt = {}) const {
    write_file_atomically(path, str(opt, path), "vtp_writer");
  }

private:
  vtp_writer& set(std::vector<detail::vtp_array>& list, detail::vtp_array a, std::string* role = nullptr) {
    if (role && role->empty()) *role = a.name;
    for (auto& b : list)
      if (b.name == a.name) {
        b = std::move(a);  // re-adding a name replaces the array: one writer per snapshot can be reused
        return *this;
      }
    list.push_back(std::move(a));
    return *this;
  }

  void check(const std::string& path, const vtp_options& opt) const {
    if (opt.compress && (opt.level < 1 || opt.level > 9))
      beamdem::detail::fail("vtp_writer: zlib level = ", opt.level, " must lie in [1, 9] (writing ", path, ")");
    for (const auto i : connectivity_) require_index("vtp_writer bond end", i, n_points_);
    for (const auto& a : point_)
      if (a.tuples != static_cast<std::size_t>(n_points_))
        beamdem::detail::fail("vtp_writer: point array '", a.name, "' has ", a.tuples, " values for ", n_points_,
                              " points (writing ", path, ")");
    for (const auto& a : cell_)
      if (a.tuples != offsets_.size())
        beamdem::detail::fail("vtp_writer: cell array '", a.name, "' has ", a.tuples, " values for ", offsets_.size(),
                              " bonds (writing ", path, ")");
  }

  index_t n_points_ = 0;
  detail::vtp_array positions_;
  std::vector<std::int64_t> connectivity_;
  std::vector<std::int64_t> offsets_;
  std::vector<detail::vtp_array> point_, cell_, field_;
  std::string vectors_name_, tensors_name_;
};

}  // namespace beamdem::io
