// tests/io/atomic_file.cpp: io/atomic_file.hpp and the writers built on it (json, csv). A
// write replaces the file whole or not at all: no temporary file is left behind, and a
// write that fails leaves the previous complete file in place.
#include <beamdem/io/atomic_file.hpp>
#include <beamdem/io/csv.hpp>
#include <beamdem/io/json.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::filesystem::path scratch(const char* name) {
  const auto d = std::filesystem::temp_directory_path() / ("beamdem_atomic_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("atomic_file: json and csv replace the file whole, leaving no temporary", "[io][atomic]") {
  const auto d = scratch("whole");
  beamdem::io::json_object j;
  j.set("F", 9.0).set("name", "disc").set("F", 1.5);  // set again: replaced in place, not repeated
  j.write((d / "summary.json").string());
  CHECK(read_all(d / "summary.json") == "{\n  \"F\": 1.5,\n  \"name\": \"disc\"\n}\n");
  beamdem::io::csv_table t({"x", "y"});
  t.add({0.25, -3}).add({1, 2});
  t.write((d / "profile.csv").string());
  CHECK(read_all(d / "profile.csv") == "x,y\n0.25,-3\n1,2\n");
  for (const auto& e : std::filesystem::directory_iterator(d)) CHECK(e.path().extension() != ".tmp");
  std::filesystem::remove_all(d);
}

TEST_CASE("atomic_file: a failed write names the path and keeps the previous file", "[io][atomic]") {
  const auto d = scratch("failed");
  const std::string path = (d / "summary.json").string();
  beamdem::io::json_object first;
  first.set("F", 1.0);
  first.write(path);
  // the temporary name is taken by a folder: the new content cannot be written
  std::filesystem::create_directory(beamdem::io::temporary_name(path));
  beamdem::io::json_object second;
  second.set("F", 2.0);
  REQUIRE_THROWS_WITH(second.write(path), Catch::Contains("summary.json"));
  CHECK(read_all(path) == "{\n  \"F\": 1\n}\n");
  std::filesystem::remove_all(d);
}

TEST_CASE("json: a scalar that is not a number is an error naming its key; an empty bin is null", "[io][json]") {
  beamdem::io::json_object j;
  REQUIRE_THROWS_WITH(j.set("sigma_xx_center", std::nan("")), Catch::Contains("sigma_xx_center") && Catch::Contains("not a finite number"));
  REQUIRE_THROWS_WITH(j.set("F", HUGE_VAL), Catch::Contains("F = inf"));
  j.set("profile", std::vector<double>{1.0, std::nan(""), -2.0}).set_null("K0");
  CHECK(j.str() == "{\n  \"profile\": [1, null, -2],\n  \"K0\": null\n}");
}
