// Oracle test: every cell_grid query against an O(N^2) brute-force scan.
#include <beamdem/core/cell_grid.hpp>

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "test_support.hpp"

using namespace beamdem;

TEMPLATE_TEST_CASE_SIG("cell_grid finds exactly the brute-force neighbours", "[cell_grid]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using grid = cell_grid<Sp>;
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> u(-1.0, 2.0);  // test data only: not required to be portable
  const int n = 1500;
  typename grid::columns x(D, n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) x(d, i) = S(u(g));
  x.col(7) = x.col(3);  // duplicates are legal
  for (const double h : {0.05, 0.2, 1.0}) {
    const grid cg(x, S(h));
    REQUIRE(cg.size() == n);
    for (const double radius : {0.0, 0.07, 0.3, 1.5}) {
      for (int q = 0; q < 60; ++q) {
        typename Sp::vector p;
        for (int d = 0; d < D; ++d) p(d) = S(u(g) * 1.4 - 0.2);  // some queries outside the box
        if (q == 0) p = x.col(3);
        std::vector<beamdem::index_t> expect;
        for (int j = 0; j < n; ++j)
          if ((x.col(j) - p).squaredNorm() <= S(radius) * S(radius)) expect.push_back(j);
        std::vector<beamdem::index_t> got = cg.within(p, S(radius));
        std::vector<beamdem::index_t> order = got;
        std::sort(got.begin(), got.end());
        CHECK(got == expect);
        CHECK(cg.within(p, S(radius)) == order);  // same order every time
      }
    }
  }
}

TEST_CASE("cell_grid order depends only on positions and cell size", "[cell_grid]") {
  using Sp = space<3, double>;
  cell_grid<Sp>::columns x(3, 4);
  x << 0, 1, 0, 1,  //
      0, 0, 0, 0,   //
      0, 0, 0, 0;
  const cell_grid<Sp> cg(x, 0.5);
  CHECK(cg.order() == std::vector<beamdem::index_t>{0, 2, 1, 3});  // cell (0) holds 0 and 2, by beamdem::index
  CHECK(cg.within(Sp::vector(0.5, 0, 0), 0.6) == std::vector<beamdem::index_t>{0, 2, 1, 3});
  const cell_grid<Sp> empty(cell_grid<Sp>::columns(3, 0), 1.0);
  CHECK(empty.within(Sp::vector::Zero(), 10).empty());
  CHECK_THROWS_AS(cell_grid<Sp>(x, 0.0), error);
}

TEST_CASE("cell_grid keeps memory bounded for sparse points", "[cell_grid]") {
  using Sp = space<3, double>;
  cell_grid<Sp>::columns x(3, 2);
  x << 0, 1e6, 0, 1e6, 0, 1e6;
  const cell_grid<Sp> cg(x, 1e-3);
  CHECK(cg.cell_count() <= 8 * 2 + 4096);
  CHECK(cg.within(Sp::vector(1e6, 1e6, 1e6), 1.0) == std::vector<beamdem::index_t>{1});
}
