// beamdem/io/checkpoint.hpp: the evolving state of a scene in one file, written atomically
// and read back bit for bit, so that a run stopped at any moment resumes from its last
// checkpoint and ends exactly as the run that was never stopped.
//
// What a scene's state is. The particles' evolving arrays (x, x_lo, v, f, q, w, t and the
// prescribed flags inv_mass, inv_inertia), the time and the step count, then each effect's
// own evolving members, which the effect lists once:
//
//   template <class Archive> void state(Archive& a) { a(dissipated, power_); }
//
// The same member saves (Archive = state_out) and restores (state_in): the list cannot
// drift between the two. An effect that keeps nothing that evolves (gravity: a constant
// field) says so with `static constexpr bool stateless = true;`. scene::state refuses, at
// compile time, a scene with an effect that does neither (contacts, whose neighbour lists
// and tangential springs are not archived yet), rather than write a checkpoint that would
// resume differently. Configuration (radii, masses, groups, bond ends, the law's
// parameters) is not archived: the caller rebuilds the scene the same way, and the file's
// fingerprint, a text the caller composes of every option that shapes the run, refuses a
// checkpoint of another run.
//
// Restoring forces f and torques t matters: velocity Verlet's first half kick uses the
// forces of the previous step, which saw the half-step velocities (damping), so forces
// recomputed from the restored state would differ in the last bits.
//
// File, little-endian: "BMDMSTAT", u32 version = 1, u32 D, u32 bytes per scalar, u32 0,
// u64 fingerprint length, the fingerprint, u64 payload length, the payload (the archive's
// values in order: arrays as their sizes then their elements), u64 FNV-1a hash of every
// preceding byte. load_checkpoint checks everything before the caller restores anything.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/detail/fnv1a.hpp>
#include <beamdem/io/atomic_file.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace beamdem::io {

static_assert(std::endian::native == std::endian::little,
              "beamdem/io/checkpoint.hpp: the checkpoint format is little-endian; add byte swaps for this host");

inline constexpr std::uint32_t checkpoint_version = 1;

namespace detail {
template <class T>
struct is_std_vector : std::false_type {};
template <class T, class A>
struct is_std_vector<std::vector<T, A>> : std::true_type {};
template <class T>
inline constexpr bool is_dense = std::is_base_of_v<Eigen::DenseBase<T>, T>;
template <class T>
inline constexpr bool is_fixed_dense = [] {
  if constexpr (is_dense<T>) return T::SizeAtCompileTime != Eigen::Dynamic;
  else return false;
}();
template <class T>
struct is_quaternion : std::false_type {};
template <class S, int O>
struct is_quaternion<Eigen::Quaternion<S, O>> : std::true_type {};
/// A struct that lists its members for archives: `template <class A> void fields(A& a)`.
template <class T, class A>
concept has_fields = requires(T& v, A& a) { v.fields(a); };
}  // namespace detail

/// Archive that appends values to `bytes`.
class state_out {
public:
  static constexpr bool loading = false;
  std::vector<unsigned char> bytes;

  template <class... T>
  void operator()(const T&... v) {
    (put(v), ...);
  }

private:
  void raw(const void* p, std::size_t n) {
    if (n == 0) return;  // an empty array's data() may be null
    const auto* c = static_cast<const unsigned char*>(p);
    bytes.insert(bytes.end(), c, c + n);
  }
  template <class T>
  void put(const T& v) {
    if constexpr (detail::is_std_vector<T>::value) {
      put(std::uint64_t(v.size()));
      if constexpr (std::is_trivially_copyable_v<typename T::value_type>) raw(v.data(), v.size() * sizeof(typename T::value_type));
      else for (const auto& e : v) put(e);
    } else if constexpr (detail::is_fixed_dense<T>) {
      for (Eigen::Index k = 0; k < v.size(); ++k) put(v.data()[k]);  // the shape is the type's
    } else if constexpr (detail::is_dense<T>) {
      put(std::int64_t(v.rows()));
      put(std::int64_t(v.cols()));
      for (Eigen::Index k = 0; k < v.size(); ++k) put(v.data()[k]);  // plain matrices: column-major storage
    } else if constexpr (detail::is_quaternion<T>::value) {
      put(v.coeffs());
    } else if constexpr (detail::has_fields<T, state_out>) {
      const_cast<T&>(v).fields(*this);  // fields() only reads through a state_out
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "beamdem::io::state_out: archive only trivially copyable values, "
                                                     "std::vector, Eigen matrices and quaternions, and structs with "
                                                     "fields(Archive&)");
      raw(&v, sizeof(T));
    }
  }
};

/// Archive that reads values back, in the order state_out wrote them. Vectors take the
/// stored size; an Eigen matrix must already have the stored shape (the caller rebuilt
/// the same scene), and a mismatch is an error that names the value.
class state_in {
public:
  static constexpr bool loading = true;

  state_in(const unsigned char* p, std::size_t n, std::string where) : p_(p), n_(n), where_(std::move(where)) {}

  template <class... T>
  void operator()(T&... v) {
    (get(v), ...);
  }
  bool finished() const { return at_ == n_; }
  std::size_t position() const { return at_; }

private:
  void raw(void* out, std::size_t k) {
    if (k == 0) return;  // an empty array's data() may be null (memcpy forbids it even for 0 bytes)
    if (k > n_ - at_)
      beamdem::detail::fail(where_, ": the state ends after ", n_, " bytes, ", at_ + k, " needed (a checkpoint of another "
                            "scene type?)");
    std::memcpy(out, p_ + at_, k);
    at_ += k;
  }
  template <class T>
  void get(T& v) {
    if constexpr (detail::is_std_vector<T>::value) {
      std::uint64_t n = 0;
      get(n);
      using E = typename T::value_type;
      if (n > (n_ - at_) / std::max<std::size_t>(1, std::is_trivially_copyable_v<E> ? sizeof(E) : 1))
        beamdem::detail::fail(where_, ": an array of ", n, " values runs past the end of the state (", n_ - at_, " bytes left)");
      v.resize(static_cast<std::size_t>(n));
      if constexpr (std::is_trivially_copyable_v<E>) raw(v.data(), v.size() * sizeof(E));
      else for (auto& e : v) get(e);
    } else if constexpr (detail::is_fixed_dense<T>) {
      for (Eigen::Index k = 0; k < v.size(); ++k) get(v.data()[k]);
    } else if constexpr (detail::is_quaternion<T>::value) {
      get(v.coeffs());
    } else if constexpr (detail::has_fields<T, state_in>) {
      v.fields(*this);
    } else if constexpr (detail::is_dense<T>) {
      std::int64_t r = 0, c = 0;
      get(r);
      get(c);
      if (r != std::int64_t(v.rows()) || c != std::int64_t(v.cols()))
        beamdem::detail::fail(where_, ": a stored array is ", r, " x ", c, ", the scene's is ", v.rows(), " x ", v.cols(),
                              " (a checkpoint of another scene)");
      for (Eigen::Index k = 0; k < v.size(); ++k) get(v.data()[k]);
    } else {
      static_assert(std::is_trivially_copyable_v<T>, "beamdem::io::state_in: archive only trivially copyable values, "
                                                     "std::vector, Eigen matrices and quaternions, and structs with "
                                                     "fields(Archive&)");
      raw(&v, sizeof(T));
    }
  }

  const unsigned char* p_;
  std::size_t n_, at_ = 0;
  std::string where_;
};

/// Writes the archive's bytes under `path` atomically, with the fingerprint of the run
/// and the space (D, scalar) it was taken in.
template <int D, class S>
void save_checkpoint(const std::string& path, std::string_view fingerprint, const state_out& state) {
  state_out f;
  f.bytes.reserve(state.bytes.size() + fingerprint.size() + 64);
  const char magic[8] = {'B', 'M', 'D', 'M', 'S', 'T', 'A', 'T'};
  for (char c : magic) f(c);
  f(checkpoint_version, std::uint32_t(D), std::uint32_t(sizeof(S)), std::uint32_t(0));
  f(std::uint64_t(fingerprint.size()));
  f.bytes.insert(f.bytes.end(), fingerprint.begin(), fingerprint.end());
  f(std::uint64_t(state.bytes.size()));
  f.bytes.insert(f.bytes.end(), state.bytes.begin(), state.bytes.end());
  f(beamdem::detail::fnv1a(f.bytes.data(), f.bytes.size()));
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(f.bytes.data()), f.bytes.size()),
                        "save_checkpoint");
}

/// A checkpoint read and checked: its payload, to restore with a state_in.
struct checkpoint_file {
  std::vector<unsigned char> bytes;
  std::size_t payload_at = 0, payload_size = 0;
  std::string path;
  state_in reader() const { return state_in(bytes.data() + payload_at, payload_size, "load_checkpoint: " + path); }
};

/// Reads `path` and checks magic, version, space, hash and that its fingerprint is
/// `fingerprint`; throws beamdem::invalid_input naming what differs.
template <int D, class S>
checkpoint_file load_checkpoint(const std::string& path, std::string_view fingerprint) {
  checkpoint_file c;
  c.path = path;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) beamdem::detail::refuse("load_checkpoint: cannot open '", path, "'");
    c.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto& b = c.bytes;
  const std::string what = "load_checkpoint: '" + path + "'";
  if (b.size() < 48 || std::memcmp(b.data(), "BMDMSTAT", 8) != 0)
    beamdem::detail::refuse(what, " is not a beamdem checkpoint (", b.size(), " bytes, bad magic)");
  std::uint64_t stored = 0;
  std::memcpy(&stored, b.data() + b.size() - 8, 8);
  if (stored != beamdem::detail::fnv1a(b.data(), b.size() - 8))
    beamdem::detail::refuse(what, " is corrupt or truncated (checksum mismatch)");
  state_in h(b.data() + 8, b.size() - 16, what);
  std::uint32_t version = 0, dim = 0, bytes = 0, zero = 0;
  std::uint64_t nf = 0;
  h(version, dim, bytes, zero, nf);
  if (version != checkpoint_version)
    beamdem::detail::refuse(what, " has format version ", version, "; this beamdem reads version ", checkpoint_version);
  if (dim != std::uint32_t(D) || bytes != sizeof(S))
    beamdem::detail::refuse(what, " holds a ", dim, "D state of ", bytes, "-byte scalars; this run is ", D, "D with ", sizeof(S),
                            "-byte scalars");
  const std::size_t at = 8 + h.position();
  if (nf > b.size() - at - 16) beamdem::detail::refuse(what, " is corrupt (fingerprint of ", nf, " bytes)");
  const std::string_view stored_fp(reinterpret_cast<const char*>(b.data() + at), nf);
  if (stored_fp != fingerprint)
    beamdem::detail::refuse(what, " was written by another run: its run is \"", stored_fp, "\", this one is \"", fingerprint,
                            "\"");
  std::uint64_t np = 0;
  std::memcpy(&np, b.data() + at + nf, 8);
  c.payload_at = at + nf + 8;
  if (np != b.size() - 8 - c.payload_at) beamdem::detail::refuse(what, " is corrupt (payload of ", np, " bytes)");
  c.payload_size = static_cast<std::size_t>(np);
  return c;
}

}  // namespace beamdem::io
