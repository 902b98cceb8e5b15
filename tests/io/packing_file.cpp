#include <beamdem/io/packing_file.hpp>
#include <beamdem/io/vtk.hpp>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "test_support.hpp"

using namespace beamdem;

namespace {
std::string tmp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("beamdem_test_packing_file_" + name)).string();
}
std::vector<char> read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
void write_all(const std::string& path, const std::vector<char>& b) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(b.data(), std::streamsize(b.size()));
}
template <class Sp>
particles<Sp> sample(int n) {
  std::mt19937_64 g(1);
  particles<Sp> p;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    typename Sp::vector x;
    for (int d = 0; d < Sp::dim; ++d) x(d) = typename Sp::scalar(double(g() % 100000) / 7.0);
    p.set(i, x, typename Sp::scalar(0.1 + double(g() % 1000) / 3000.0), typename Sp::scalar(1500), i % 3);
  }
  if (n > 2) p.prescribe(2);
  return p;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("packing file round trip is exact", "[io]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const auto p = sample<Sp>(50);
  const std::vector<bond_pair> bonds{{0, 1}, {1, 2}, {3, 49}};
  const auto path = tmp_path("rt_" + std::to_string(D) + "_" + std::to_string(sizeof(S)));
  save_packing(path, p, bonds);
  const auto q = load_packing<Sp>(path);
  CHECK((q.particles.x.array() == p.x.array()).all());
  CHECK((q.particles.radius == p.radius).all());
  CHECK((q.particles.mass == p.mass).all());
  CHECK((q.particles.inv_mass == p.inv_mass).all());
  CHECK((q.particles.inertia == p.inertia).all());
  CHECK((q.particles.inv_inertia == p.inv_inertia).all());
  CHECK(q.particles.group == p.group);
  CHECK(q.bonds == bonds);
  write_packing_text(path + ".txt", p, bonds);
  CHECK(std::filesystem::file_size(path + ".txt") > 0);
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".txt");
}

TEST_CASE("bad packing files give a clear error", "[io]") {
  using Sp = space<3, double>;
  const auto p = sample<Sp>(20);
  const auto path = tmp_path("bad");
  save_packing(path, p, {{0, 1}});
  const auto good = read_all(path);

  auto b = good;
  b.resize(b.size() - 9);
  write_all(path, b);
  CHECK_THROWS_WITH(load_packing<Sp>(path), Catch::Contains("truncated"));

  b = good;
  b[60] ^= 0x10;
  write_all(path, b);
  CHECK_THROWS_WITH(load_packing<Sp>(path), Catch::Contains("checksum"));

  b = good;
  b[8] = 2;  // version
  write_all(path, b);
  CHECK_THROWS_WITH(load_packing<Sp>(path), Catch::Contains("version 2"));

  b = good;
  b[0] = 'X';
  write_all(path, b);
  CHECK_THROWS_WITH(load_packing<Sp>(path), Catch::Contains("magic"));

  write_all(path, good);
  using S2d = space<2, double>;
  CHECK_THROWS_WITH(load_packing<S2d>(path), Catch::Contains("3D"));
  using Sf = space<3, float>;
  CHECK_THROWS_WITH(load_packing<Sf>(path), Catch::Contains("scalars"));
  CHECK_NOTHROW(load_packing<Sp>(path));
  CHECK_THROWS_AS(load_packing<Sp>(path + ".missing"), error);
  std::filesystem::remove(path);
}

TEST_CASE("VTK output", "[io]") {
  using Sp = space<2, double>;
  const auto p = sample<Sp>(10);
  const auto path = tmp_path("p.vtk");
  for (bool bin : {false, true}) {
    write_vtk(path, p, {{0, 1}, {2, 3}}, vtk_options{bin});
    const auto text = read_all(path);
    const std::string head(text.begin(), text.begin() + 80);
    CHECK(head.find("# vtk DataFile Version 3.0") == 0);
    CHECK(std::string(text.begin(), text.end()).find("LINES 2 6") != std::string::npos);
  }
  CHECK_THROWS_AS(write_vtk(path, p, {{0, 10}}), error);
  std::filesystem::remove(path);
}
