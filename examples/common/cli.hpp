// examples/common/cli.hpp: the small command-line parser every example uses, so each
// accepts --help and --json FILE the same way. Options are "--name value" or "--flag".
#pragma once

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace examples {

class cli {
public:
  cli(int argc, char** argv, std::string usage) : usage_(std::move(usage)) {
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::printf("%s\n", usage_.c_str());
        std::exit(0);
      }
      if (a.rfind("--", 0) != 0) fail("unexpected argument '" + a + "'");
      a = a.substr(2);
      const auto eq = a.find('=');
      if (eq != std::string::npos)
        values_[a.substr(0, eq)] = a.substr(eq + 1);
      else if (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0)
        values_[a] = argv[++k];
      else
        values_[a] = "";
    }
  }
  bool has(const std::string& name) const { return used(name), values_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& def) const {
    used(name);
    const auto it = values_.find(name);
    return it == values_.end() ? def : it->second;
  }
  double get(const std::string& name, double def) const {
    const std::string s = get(name, std::string());
    if (s.empty()) return def;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end) fail("option --" + name + " expects a number, got '" + s + "'");
    return v;
  }
  long long get_int(const std::string& name, long long def) const {
    const double v = get(name, double(def));
    if (v != double((long long)v)) fail("option --" + name + " expects an integer");
    return (long long)v;
  }
  /// A comma-separated list of numbers ("0.04,0.1,0.3"); empty when the option is absent.
  std::vector<double> get_list(const std::string& name) const {
    std::vector<double> out;
    const std::string s = get(name, std::string());
    std::size_t b = 0;
    while (b < s.size()) {
      const std::size_t e = std::min(s.find(',', b), s.size());
      const std::string item = s.substr(b, e - b);
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || end == item.c_str() || *end)
        fail("option --" + name + " expects numbers separated by commas, got '" + s + "'");
      out.push_back(v);
      b = e + 1;
    }
    if (has(name) && out.empty()) fail("option --" + name + " expects numbers separated by commas");
    return out;
  }
  /// Call after reading every option: unknown options are errors, not silently ignored.
  void check_unknown() const {
    for (const auto& [k, v] : values_)
      if (!known_.count(k)) fail("unknown option --" + k);
  }

private:
  [[noreturn]] void fail(const std::string& msg) const {
    std::fprintf(stderr, "error: %s\n\n%s\n", msg.c_str(), usage_.c_str());
    std::exit(2);
  }
  void used(const std::string& name) const { known_[name] = true; }
  std::string usage_;
  std::map<std::string, std::string> values_;
  mutable std::map<std::string, bool> known_;
};

}  // namespace examples
