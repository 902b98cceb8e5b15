// examples/common/cli.hpp: the strict command-line parser every example uses, so each
// accepts --help, --version and its options the same way and refuses a bad value before
// any work starts.
//
// Syntax: "--name value", "--name=value" or "--name" (a flag). A token after "--name" that
// does not start with "--" is its value; a value that starts with "--" needs "--name=value".
//
// Rules (each broken rule prints "error: ..." naming the option, the value and what was
// expected, then the usage, and exits with status 2):
// - a number is the whole token ("1e3x", "2 ", "0x10" are refused); NaN and inf are
//   refused unless the getter is asked for them (get_extended);
// - an integer is the whole token, within the getter's limits (by default those of
//   long long): "1e3" is 1000, "2.9" and "1e19" are refused, nothing wraps;
// - an option given with no value ("--lambda" last, "--lambda --out x") or an empty one
//   ("--lambda=") is refused by every value getter: it never means "the default";
// - flag(name) is a boolean: "--flag" is true, absent is false, and any value
//   ("--to-failure=no", "--to-failure no") is refused;
// - has(name) only says whether the option was given, in any form. An option the program
//   reads only through has() is a flag, so check_unknown() refuses it if it carries a value;
// - an option given twice counts with its last value (scripts/k_seeds.sh overrides a
//   pinned --solver that way);
// - check_unknown() refuses options no getter asked for;
// - range getters (get(name, def, lo, hi), get_positive, get_int(name, def, lo, hi), ...)
//   check the given value, not the default: a default outside the range is a sentinel
//   ("0: from --particles") that the user cannot type by accident.
// Output paths: get_output_dir / get_output_file check, before the work, that the path can
// be created and written (a probe file is created and removed in the nearest existing
// directory; as root, permission bits do not stop a write, so the probe is the only
// honest test).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/version.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace examples {

/// Prints the error that ended a program and returns its exit status: 2 for a value the
/// library refused before any work (beamdem::invalid_input), as for a bad option; 1 for a
/// failure met while running.
inline int exit_status(const std::exception& e) {
  std::fprintf(stderr, "\nerror: %s\n", e.what());
  return dynamic_cast<const beamdem::invalid_input*>(&e) ? 2 : 1;
}

/// An interval of allowed values for a number option, with open or closed ends.
struct range {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  static range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static range open(double lo, double hi) { return {lo, hi, true, true}; }
  static range half_open(double lo, double hi) { return {lo, hi, false, true}; }  ///< [lo, hi)
  static range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }  ///< > lo
  static range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "must be > 0", "must lie in [0, 1)".
  std::string str() const {
    const bool no_hi = std::isinf(hi), no_lo = std::isinf(lo);
    if (no_hi && no_lo) return "must be a finite number";
    if (no_hi) return std::string("must be ") + (lo_open ? "> " : ">= ") + num(lo);
    if (no_lo) return std::string("must be ") + (hi_open ? "< " : "<= ") + num(hi);
    return std::string("must lie in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
  }
  static std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    // the shortest of %.6g .. %.17g that reads back exactly: 0.1 prints as 0.1
    for (int p = 6; p < 17; ++p) {
      char c[64];
      std::snprintf(c, sizeof c, "%.*g", p, v);
      if (std::strtod(c, nullptr) == v) return c;
    }
    return b;
  }
};

/// Spellings the examples used before they took one convention (one name per quantity:
/// words as --radius, --height, --tolerance; symbols of the model as --E_M, --sigma_f),
/// each with its one spelling now: check_unknown() names it. check_cli.cmake (ctest
/// example_cli_convention) keeps every example's --help to the convention.
inline constexpr std::pair<const char*, const char*> renamed[] = {
    {"R", "radius"}, {"h", "height"}, {"tol", "tolerance"}, {"sigma-f", "sigma_f"}, {"tau-f", "tau_f"}};

class cli {
public:
  cli(int argc, char** argv, std::string usage) : usage_(std::move(usage)) {
    const std::string prog = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "example";
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::printf("%s\n", usage_.c_str());
        std::exit(0);
      }
      if (a == "--version") {
        std::printf("%s (beamdem %s)\n", prog.c_str(), BEAMDEM_VERSION_STRING);
        std::exit(0);
      }
      if (a.rfind("--", 0) != 0 || a.size() == 2)
        fail("unexpected argument '" + a + "' (options are --name value, --name=value or --flag)");
      a = a.substr(2);
      std::string name;
      std::optional<std::string> value;
      if (const auto eq = a.find('='); eq != std::string::npos) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
        if (name.empty()) fail("unexpected argument '--" + a + "' (no option name before '=')");
      } else {
        name = a;
        if (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0) value = argv[++k];
      }
      values_[name] = value;  // given twice, the last counts: scripts override pinned options so
    }
  }

  /// Whether the option was given, in any form (flag or value).
  bool has(const std::string& name) const {
    touch(name, query::has);
    return values_.count(name) > 0;
  }
  /// A boolean flag: true if given; a value (even "yes" or "no") is refused.
  bool flag(const std::string& name) const {
    touch(name, query::read);
    const auto it = values_.find(name);
    if (it == values_.end()) return false;
    if (it->second) fail("option --" + name + " is a flag and takes no value, got '" + *it->second + "'");
    return true;
  }

  /// A string option; given, it must carry a non-empty value.
  std::string get(const std::string& name, const std::string& def) const {
    const auto v = raw(name, "a value");
    return v ? *v : def;
  }
  /// A string option restricted to `choices` (the default need not be one of them).
  std::string get_choice(const std::string& name, const std::string& def,
                         std::initializer_list<const char*> choices) const {
    const auto v = raw(name, "a value");
    if (!v) return def;
    std::string list;
    for (const char* c : choices) {
      if (*v == c) return *v;
      list += (list.empty() ? "" : ", ") + std::string(c);
    }
    fail("option --" + name + " = '" + *v + "': must be one of " + list);
  }

  /// A finite number (NaN and inf refused).
  double get(const std::string& name, double def) const { return get(name, def, range{}); }
  /// A finite number in the closed interval [lo, hi].
  double get(const std::string& name, double def, double lo, double hi) const {
    return get(name, def, range::closed(lo, hi));
  }
  /// A finite number in `r` (range::above(0), range::half_open(0, 1), ...).
  double get(const std::string& name, double def, const range& r) const {
    const auto v = raw(name, "a number");
    if (!v) return def;
    const double x = parse_number(name, *v, false);
    if (!r.contains(x)) fail("option --" + name + " = " + *v + " is out of range: it " + r.str());
    return x;
  }
  /// A number > 0 (lengths, moduli, tolerances).
  double get_positive(const std::string& name, double def) const { return get(name, def, range::above(0)); }
  /// A number >= 0 (0 usually meaning "off").
  double get_nonnegative(const std::string& name, double def) const { return get(name, def, range::at_least(0)); }
  /// A number that may also be nan, inf or -inf: only for options that document it.
  double get_extended(const std::string& name, double def) const {
    const auto v = raw(name, "a number");
    return v ? parse_number(name, *v, true) : def;
  }

  /// An integer within the range of long long; "1e3" is 1000, "2.9" and "1e19" are refused.
  long long get_int(const std::string& name, long long def) const {
    return get_int(name, def, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
  }
  /// An integer in [lo, hi].
  long long get_int(const std::string& name, long long def, long long lo, long long hi) const {
    const auto v = raw(name, "an integer");
    if (!v) return def;
    const long long x = parse_integer(name, *v);
    if (x < lo || x > hi) fail("option --" + name + " = " + *v + " is out of range: it " + int_range(lo, hi));
    return x;
  }
  /// An unsigned 64-bit integer (seeds): [0, 2^64 - 1], no sign.
  std::uint64_t get_uint64(const std::string& name, std::uint64_t def) const {
    const auto v = raw(name, "an integer");
    if (!v) return def;
    const std::string lim = "it must lie in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
    const char *b = v->data(), *e = b + v->size();
    if (b != e && *b == '+') ++b;
    std::uint64_t x = 0;
    const auto r = std::from_chars(b, e, x);
    if (r.ec == std::errc() && r.ptr == e && b != e) return x;
    if (r.ec == std::errc::result_out_of_range && r.ptr == e) fail("option --" + name + " = " + *v + " is out of range: " + lim);
    double d = 0;  // "1e3", "-1"
    const auto rd = std::from_chars(b, e, d);
    if (b == e || rd.ptr != e || rd.ec != std::errc() || !std::isfinite(d) || d != std::trunc(d))
      fail("option --" + name + " expects a non-negative integer, got '" + *v + "'");
    // 2^64 is exact in double: [0, 2^64) converts without undefined behaviour
    if (!(d >= 0 && d < 18446744073709551616.0)) fail("option --" + name + " = " + *v + " is out of range: " + lim);
    return static_cast<std::uint64_t>(d);
  }

  /// A comma-separated list of finite numbers ("0.04,0.1,0.3"); empty when the option is
  /// absent. Given, it must hold at least one number and no empty item.
  std::vector<double> get_list(const std::string& name) const { return get_list(name, {}, range{}); }
  /// The same with a default (used when the option is absent) and a range for every item.
  std::vector<double> get_list(const std::string& name, const std::vector<double>& def, const range& r) const {
    const auto v = raw(name, "numbers separated by commas");
    if (!v) return def;
    std::vector<double> out;
    std::size_t b = 0;
    const std::string& s = *v;
    while (b <= s.size()) {
      const std::size_t e = std::min(s.find(',', b), s.size());
      const std::string item = s.substr(b, e - b);
      if (item.empty())
        fail("option --" + name + " expects numbers separated by commas, got '" + s + "' (an empty item)");
      const double x = parse_number(name, item, false, s);
      if (!r.contains(x))
        fail("option --" + name + " item " + item + " (in '" + s + "') is out of range: it " + r.str());
      out.push_back(x);
      b = e + 1;
    }
    return out;
  }

  /// A comma-separated list of integers in [lo, hi] (seeds: "1,2,3"), each a whole token
  /// as for get_int; `def` when the option is absent. Given, it must hold at least one.
  std::vector<long long> get_int_list(const std::string& name, const std::vector<long long>& def, long long lo,
                                      long long hi) const {
    const auto v = raw(name, "integers separated by commas");
    if (!v) return def;
    std::vector<long long> out;
    const std::string& s = *v;
    for (std::size_t b = 0; b <= s.size();) {
      const std::size_t e = std::min(s.find(',', b), s.size());
      const std::string item = s.substr(b, e - b);
      if (item.empty())
        fail("option --" + name + " expects integers separated by commas, got '" + s + "' (an empty item)");
      const long long x = parse_integer(name, item);
      if (x < lo || x > hi)
        fail("option --" + name + " item " + item + " (in '" + s + "') is out of range: it " + int_range(lo, hi));
      out.push_back(x);
      b = e + 1;
    }
    return out;
  }

  /// An output folder: checked before the work that it is, or can be created as, a
  /// writable directory. Nothing is created.
  std::string get_output_dir(const std::string& name, const std::string& def) const {
    const std::string p = get(name, def);
    if (!p.empty()) check_output(name, p, true, true);
    return p;
  }
  /// An output file: checked that it is not a directory and that its folder exists and is
  /// writable; with `folder_created` (the program creates the file's folder, as packing does
  /// inside --out) a missing folder is allowed if it can be created. Nothing is created (a
  /// probe file is created and removed).
  std::string get_output_file(const std::string& name, const std::string& def, bool folder_created = false) const {
    const std::string p = get(name, def);
    if (!p.empty()) check_output(name, p, false, folder_created);
    return p;
  }

  /// Call after reading every option: unknown options are errors, not silently ignored,
  /// and an option read only as has() (a flag) must not carry a value.
  void check_unknown() const {
    for (const auto& [k, v] : values_) {
      const auto it = known_.find(k);
      if (it == known_.end()) {
        for (const auto& [old_name, name] : renamed)
          if (k == old_name) fail("unknown option --" + k + ": the examples spell it --" + name + " (docs/howto.md, \"Options\")");
        fail("unknown option --" + k + " (see --help)");
      }
      if (it->second == query::has && v)
        fail("option --" + k + " is a flag and takes no value, got '" + *v + "'");
    }
  }

  /// A command-line error found by the program itself (two options that do not go
  /// together): the message, the usage, exit status 2.
  [[noreturn]] void fail(const std::string& msg) const {
    std::fprintf(stderr, "error: %s\n\n%s\n", msg.c_str(), usage_.c_str());
    std::exit(2);
  }

private:
  // how an option was read: only through has() (a flag), or by a getter (flag or value)
  enum class query { has, read };

  void touch(const std::string& name, query q) const {
    auto [it, added] = known_.emplace(name, q == query::has ? query::has : query::read);
    if (!added && q != query::has) it->second = query::read;
  }
  // The value of a value option: nullopt if absent; a given option without a value, or an
  // empty one, is refused with what was expected.
  std::optional<std::string> raw(const std::string& name, const char* expected) const {
    touch(name, query::read);
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    if (!it->second) fail("option --" + name + " needs " + expected + " (--" + name + " VALUE or --" + name + "=VALUE)");
    if (it->second->empty()) fail("option --" + name + "= has an empty value; it needs " + expected);
    return it->second;
  }
  // The whole token as a double (from_chars: no locale, no leading blanks, no hex).
  double parse_number(const std::string& name, const std::string& s, bool extended,
                      const std::string& whole = {}) const {
    const std::string& shown = whole.empty() ? s : whole;
    const char* b = s.data();
    const char* e = b + s.size();
    if (b != e && *b == '+') ++b;  // from_chars takes no '+'
    double x = 0;
    const auto r = std::from_chars(b, e, x);
    if (r.ptr != e || b == e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
      fail("option --" + name + " expects a number, got '" + shown + "'");
    if (r.ec == std::errc::result_out_of_range)
      fail("option --" + name + " = " + shown + " is out of the range of a double (about 2.2e-308 to 1.8e308 in magnitude)");
    if (!extended && !std::isfinite(x)) fail("option --" + name + " = " + shown + ": must be a finite number");
    return x;
  }
  // The whole token as a long long: an integer literal, or a number in exponent form
  // whose value is a whole number within the range of long long ("1e3").
  long long parse_integer(const std::string& name, const std::string& s) const {
    const char* b = s.data();
    const char* e = b + s.size();
    if (b != e && *b == '+') ++b;
    long long x = 0;
    const auto r = std::from_chars(b, e, x);
    const std::string lim = "[" + std::to_string(std::numeric_limits<long long>::min()) + ", " +
                            std::to_string(std::numeric_limits<long long>::max()) + "]";
    if (r.ec == std::errc() && r.ptr == e && b != e) return x;
    if (r.ec == std::errc::result_out_of_range && r.ptr == e)
      fail("option --" + name + " = " + s + " is out of range: an integer must lie in " + lim);
    double d = 0;
    const auto rd = std::from_chars(b, e, d);
    if (b == e || rd.ptr != e || rd.ec != std::errc() || !std::isfinite(d))
      fail("option --" + name + " expects an integer, got '" + s + "'");
    if (d != std::trunc(d)) fail("option --" + name + " expects an integer, got '" + s + "'");
    // 2^63 is exact in double: [-2^63, 2^63) converts without undefined behaviour
    if (!(d >= -9223372036854775808.0 && d < 9223372036854775808.0))
      fail("option --" + name + " = " + s + " is out of range: an integer must lie in " + lim);
    return static_cast<long long>(d);
  }
  static std::string int_range(long long lo, long long hi) {
    constexpr long long mn = std::numeric_limits<long long>::min(), mx = std::numeric_limits<long long>::max();
    if (hi == mx) return "must be >= " + std::to_string(lo);
    if (lo == mn) return "must be <= " + std::to_string(hi);
    return "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  // The path, or its nearest existing ancestor, must be a directory in which a file can be
  // created; an existing output file must not be a directory, an output folder must be one.
  void check_output(const std::string& name, const std::string& p, bool dir, bool parents_created) const {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path path = fs::absolute(fs::path(p), ec);
    if (ec) fail("option --" + name + " = '" + p + "': " + ec.message());
    const auto st = fs::status(path, ec);
    fs::path probe_dir;
    if (fs::exists(st)) {
      if (dir && !fs::is_directory(st)) fail("option --" + name + " = '" + p + "' exists and is not a directory");
      if (!dir && fs::is_directory(st)) fail("option --" + name + " = '" + p + "' is a directory, not a file");
      probe_dir = dir ? path : path.parent_path();
    } else {
      fs::path a = path.parent_path();
      if (!parents_created && !fs::is_directory(a, ec))
        fail("option --" + name + " = '" + p + "': the folder '" + a.string() + "' does not exist");
      // the nearest existing ancestor; every missing level is created by the program
      while (!a.empty() && !fs::exists(a, ec) && a != a.root_path()) a = a.parent_path();
      if (!fs::is_directory(a, ec))
        fail("option --" + name + " = '" + p + "': '" + a.string() + "' is not a directory, so the output cannot be created");
      probe_dir = a;
    }
    const std::string probe = (probe_dir / (".beamdem-write-probe-" + std::to_string(::getpid()))).string();
    const int fd = ::open(probe.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600);
    if (fd < 0)
      fail("option --" + name + " = '" + p + "': cannot write in '" + probe_dir.string() + "' (" +
           std::strerror(errno) + ")");
    ::close(fd);
    ::unlink(probe.c_str());
  }

  std::string usage_;
  std::map<std::string, std::optional<std::string>> values_;
  mutable std::map<std::string, query> known_;
};

}  // namespace examples
