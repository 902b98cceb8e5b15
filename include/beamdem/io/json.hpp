// beamdem/io/json.hpp: a minimal JSON object writer for result summaries (flat keys,
// numbers, strings, booleans, arrays of numbers, nested objects). Numbers are written
// in shortest round-trip form. A non-finite scalar is an error naming its key (a result
// that is not a number must not pass for one); in an array it becomes null, the value of
// an empty bin (JSON has no NaN), and set_null writes a scalar's "not applicable".
#pragma once

#include <beamdem/io/atomic_file.hpp>

#include <beamdem/core/error.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace beamdem::io {

class json_object {
public:
  json_object& set(std::string_view key, double v) {
    if (!std::isfinite(v)) detail::fail("summary: ", key, " = ", v, " is not a finite number");
    return raw(key, number(v));
  }
  json_object& set_null(std::string_view key) { return raw(key, "null"); }
  json_object& set(std::string_view key, long long v) { return raw(key, std::to_string(v)); }
  json_object& set(std::string_view key, int v) { return raw(key, std::to_string(v)); }
  json_object& set(std::string_view key, bool v) { return raw(key, v ? "true" : "false"); }
  json_object& set(std::string_view key, const char* v) { return raw(key, quote(v)); }
  json_object& set(std::string_view key, const std::string& v) { return raw(key, quote(v)); }
  json_object& set(std::string_view key, const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + number(v[k]);
    return raw(key, s + "]");
  }
  json_object& set(std::string_view key, const json_object& o) { return raw(key, o.str()); }

  std::string str() const {
    std::string s = "{";
    for (std::size_t k = 0; k < items_.size(); ++k) s += (k ? ",\n  " : "\n  ") + items_[k];
    return s + (items_.empty() ? "}" : "\n}");
  }

  /// Writes the object to `path` atomically (io/atomic_file.hpp: a killed run leaves the
  /// previous complete file or the new one); an unwritable path is an error naming it.
  void write(const std::string& path) const { write_file_atomically(path, str() + '\n', "json"); }

  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }
  static std::string quote(std::string_view v) {
    std::string s = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') s += '\\';
      if (c == '\n') {
        s += "\\n";
        continue;
      }
      s += c;
    }
    return s + "\"";
  }

private:
  // a key set again replaces its value in place (a summary rewritten as the run goes, or
  // two parts of a run naming the same quantity), so every key appears once
  json_object& raw(std::string_view key, const std::string& value) {
    const std::string head = quote(key) + ": ";
    for (auto& item : items_)
      if (item.compare(0, head.size(), head) == 0) return item = head + value, *this;
    items_.push_back(head + value);
    return *this;
  }
  std::vector<std::string> items_;
};

}  // namespace beamdem::io
