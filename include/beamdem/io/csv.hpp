// beamdem/io/csv.hpp: a small CSV table writer for profiles and sweeps: one header line
// of column names, then rows of numbers in shortest round-trip form (non-finite values
// are written as "nan", which numpy.genfromtxt and pandas read back).
#pragma once

#include <beamdem/io/atomic_file.hpp>

#include <beamdem/core/error.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace beamdem::io {

class csv_table {
public:
  explicit csv_table(std::vector<std::string> columns) : columns_(std::move(columns)) {
    if (columns_.empty()) beamdem::detail::fail("csv_table: a table needs at least one column");
    for (const auto& c : columns_)
      if (c.find_first_of(",\"\n") != std::string::npos)
        beamdem::detail::fail("csv_table: column name '", c, "' must not contain a comma, quote or newline");
  }

  /// Appends a row; its length must match the number of columns.
  csv_table& add(const std::vector<double>& row) {
    if (row.size() != columns_.size())
      beamdem::detail::fail("csv_table: row of ", row.size(), " values for ", columns_.size(), " columns");
    rows_.push_back(row);
    return *this;
  }

  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& columns() const { return columns_; }

  /// Writes the table to `path` atomically (io/atomic_file.hpp); an unwritable path is an
  /// error naming it.
  void write(const std::string& path) const {
    std::string out;
    for (std::size_t k = 0; k < columns_.size(); ++k) out += (k ? "," : "") + columns_[k];
    out += '\n';
    for (const auto& r : rows_) {
      for (std::size_t k = 0; k < r.size(); ++k) out += (k ? "," : "") + number(r[k]);
      out += '\n';
    }
    write_file_atomically(path, out, "csv_table");
  }

  static std::string number(double v) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }

private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace beamdem::io
