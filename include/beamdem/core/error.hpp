// beamdem/core/error.hpp: the one exception type, and checked preconditions whose
// messages name the offending value and the limit it broke.
#pragma once

#include <charconv>
#include <cmath>
#include <string_view>
#include <type_traits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace beamdem {

/// Thrown for every violated precondition or detected numerical failure.
/// what() is a full sentence: "beamdem: <what> = <value> must be <limit>".
class error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The error of a value refused before any work (a precondition: a negative radius, a
/// hole ratio out of [0, 1), a run larger than the memory), as opposed to a failure met
/// while working (no equilibrium, a non-finite state). Programs exit 2 on it, as on a bad
/// command line, and 1 on other errors.
class invalid_input : public error {
public:
  using error::error;
};

namespace detail {

/// Writes a value; floating-point values in their shortest round-trip form (0.7, not
/// 0.69999999999999996), so messages show the number the user typed.
template <class T>
void write_part(std::ostringstream& os, const T& v) {
  if constexpr (std::is_floating_point_v<std::decay_t<T>>) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    os << std::string_view(buf, static_cast<std::size_t>(r.ptr - buf));
  } else {
    os << v;
  }
}

/// "beamdem: " followed by the parts (numbers in shortest round-trip form).
template <class... Parts>
std::string message(Parts&&... parts) {
  std::ostringstream os;
  os << "beamdem: ";
  (write_part(os, parts), ...);
  return os.str();
}

template <class... Parts>
[[noreturn]] void fail(Parts&&... parts) {
  throw error(message(std::forward<Parts>(parts)...));
}

/// fail for a refused input value (invalid_input).
template <class... Parts>
[[noreturn]] void refuse(Parts&&... parts) {
  throw invalid_input(message(std::forward<Parts>(parts)...));
}

}  // namespace detail

/// `what` = value must be > 0 (and finite).
template <class T>
void require_positive(const char* what, T value) {
  if (!std::isfinite(static_cast<double>(value)) || !(value > T(0)))
    detail::refuse(what, " = ", value, " must be finite and > 0");
}

/// `what` = value must be finite.
template <class T>
void require_finite(const char* what, T value) {
  if (!std::isfinite(static_cast<double>(value))) detail::refuse(what, " = ", value, " must be finite");
}

/// `what` = value must lie in [lo, hi) (half-open, as for a hole ratio lambda).
template <class T>
void require_in_half_open(const char* what, T value, T lo, T hi) {
  if (std::isnan(static_cast<double>(value)) || !(value >= lo && value < hi)) detail::refuse(what, " = ", value, " must lie in [", lo, ", ", hi, ")");
}

/// Index in [0, n).
template <class I, class N>
void require_index(const char* what, I i, N n) {
  if (i < 0 || static_cast<long long>(i) >= static_cast<long long>(n))
    detail::refuse(what, " = ", i, " is out of range [0, ", n, ")");
}

}  // namespace beamdem
