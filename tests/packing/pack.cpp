// Packing acceptance: phi, CV, overlaps, containment, reproducibility, hard cases.
#include <beamdem/packing/pack.hpp>
#include <beamdem/packing/prism.hpp>
#include <beamdem/packing/stats.hpp>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "test_support.hpp"

using namespace beamdem;
using S2 = space<2, double>;
using S3 = space<3, double>;

namespace {

// Body radius holding about n particles of the distribution at fraction phi.
double disc_radius(double n, const radius_distribution<double>& d, double phi, double lambda) {
  return std::sqrt(n * d.moment(2) / phi / (1 - lambda * lambda));
}
double tablet_radius(double n, const radius_distribution<double>& d, double phi, double lambda, double h_over_R) {
  return std::cbrt(n * 4.0 / 3.0 * d.moment(3) / phi / h_over_R / (1 - lambda * lambda));
}

template <class Dom>
void check_packing(const particles<typename Dom::space_type>& p, const Dom& body, double phi, double cv) {
  CHECK(volume_fraction(p, body) == Approx(phi).margin(0.005));
  const auto sz = size_statistics(p);
  CHECK(sz.cv == Approx(cv).margin(0.02));
  const auto ov = overlap_statistics(p);
  CHECK(ov.mean <= 1e-3);
  CHECK(ov.max <= 5e-3);
  beamdem::index_t outside = 0;
  for (beamdem::index_t i = 0; i < p.size(); ++i) outside += !body.contains(p.x.col(i), p.radius(i));
  CHECK(outside == 0);
}

}  // namespace

TEST_CASE("2D disc packings with and without hole", "[pack]") {
  const double n = 3000 * std::max(0.5, test::scale());
  const radius_distribution<double> sizes(1e-4, 0.3);
  for (const double lambda : {0.0, 0.3}) {
    const disc<double> body(disc_radius(n, sizes, 0.82, lambda), lambda);
    pack_options<double> o;
    o.seed = 3;
    pack_report<double> rep;
    const auto p = pack(body, sizes, o, &rep);
    INFO("lambda " << lambda << " iterations " << rep.iterations);
    CHECK(std::abs(p.size() - n) < 0.05 * n);
    check_packing(p, body, default_target_phi<2>, 0.3);
    CHECK(rep.max_overlap <= 5e-3);
  }
}

TEST_CASE("3D tablet packings with and without hole", "[pack]") {
  // Small tablets have a large wall share, where the packing is looser, so the global
  // fraction reachable at N = 6000 is below the 0.64 of the reference tablet.
  const double n = 6000 * std::max(0.5, test::scale());
  const radius_distribution<double> sizes(1e-4, 0.3);
  for (const double lambda : {0.0, 0.25}) {
    const double R = tablet_radius(n, sizes, 0.60, lambda, 0.8);
    const cylinder<S3> body(R, 0.8 * R, lambda);
    pack_options<double> o;
    o.target_phi = 0.60;
    const auto p = pack(body, sizes, o);
    INFO("lambda " << lambda);
    check_packing(p, body, 0.60, 0.3);
  }
}

TEST_CASE("packing is bit-reproducible from the seed", "[pack]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  const disc<double> body(30.0, 0.2);
  pack_options<double> o;
  o.seed = 11;
  const auto a = pack(body, sizes, o), b = pack(body, sizes, o);
  REQUIRE(a.size() == b.size());
  CHECK((a.x.array() == b.x.array()).all());
  CHECK((a.radius == b.radius).all());
  o.seed = 12;
  const auto c = pack(body, sizes, o);
  CHECK(!(c.size() == a.size() && (c.x.array() == a.x.array()).all()));
}

TEST_CASE("packing in float and in a polygon prism", "[pack]") {
  const radius_distribution<float> sizes(1.0f, 0.3f);
  const disc<float> body(25.0f);
  const auto p = pack(body, sizes);
  for (beamdem::index_t i = 0; i < p.size(); ++i) REQUIRE(body.contains(p.x.col(i), p.radius(i)));
  // a square tablet with a square hole (2D polygon)
  polygon<double> sq;
  for (auto [x, y] : {std::pair{0., 0.}, {0., 40.}, {40., 40.}, {40., 0.}, {0., 0.}}) sq.outer().push_back({x, y});
  sq.inners().emplace_back();
  for (auto [x, y] : {std::pair{15., 15.}, {25., 15.}, {25., 25.}, {15., 25.}, {15., 15.}}) sq.inners().back().push_back({x, y});
  const prism<S2> pr(sq);
  const radius_distribution<double> sd(1.0, 0.3);
  pack_options<double> o;
  o.target_phi = 0.80;  // 90-degree corners leave gaps a small body cannot fill at 0.82
  const auto q = pack(pr, sd, o);
  check_packing(q, pr, 0.80, 0.3);
}

TEST_CASE("hard cases stay in tolerance or fail clearly", "[pack][hard]") {
  SECTION("CV 0.5") {
    const radius_distribution<double> sizes(1.0, 0.5);
    const disc<double> body(disc_radius(3000 * std::max(0.5, test::scale()), sizes, 0.82, 0.2), 0.2);
    const auto p = pack(body, sizes);
    check_packing(p, body, 0.82, 0.5);
  }
  SECTION("a hole a few particles wide: lambda = 0.02 at reference resolution") {
    // reference: R = 2 cm, mean radius 120 um, so a = 0.02 R = 3.3 mean radii
    const radius_distribution<double> sizes(1.0, 0.3);
    const double R = test::scale() < 1 ? 60.0 : 167.0;
    const disc<double> body(R, 0.02 * 167.0 / R);
    try {
      const auto p = pack(body, sizes);
      check_packing(p, body, 0.82, 0.3);
    } catch (const error& e) {  // allowed by the issue: a clear error, never a hang
      CHECK_THAT(e.what(), Catch::Contains("not reachable") || Catch::Contains("budget"));
    }
  }
  SECTION("a tablet 4 diameters thick") {
    const radius_distribution<double> sizes(1.0, 0.3);
    const cylinder<S3> body(25.0, 8.0);
    pack_options<double> o;
    o.target_phi = 0.58;  // the wall layers are half of this tablet
    const auto p = pack(body, sizes, o);
    check_packing(p, body, 0.58, 0.3);
    o.target_phi = 0.64;  // beyond what 4 diameters allow: clear error
    CHECK_THROWS_WITH(pack(body, sizes, o), Catch::Contains("not reachable") || Catch::Contains("budget"));
  }
  SECTION("unreachable phi") {
    const radius_distribution<double> sizes(1.0, 0.3);
    pack_options<double> o;
    o.target_phi = 0.93;
    CHECK_THROWS_WITH(pack(disc<double>(30.0), sizes, o), Catch::Contains("not reachable") || Catch::Contains("budget"));
    try {  // the typed error a caller retries on: where the packing stopped, below the target
      pack(disc<double>(30.0), sizes, o);
      FAIL("phi = 0.93 was reached");
    } catch (const pack_jammed& e) {
      CHECK(e.phi_reached > 0.7);
      CHECK(e.phi_reached <= 0.93);
    }
    o.target_phi = 0.78;
    CHECK_THROWS_WITH(pack(box<S3>(S3::vector::Zero(), S3::vector(16, 16, 16)), sizes, o),
                      Catch::Contains("not reachable") || Catch::Contains("budget"));
    o.target_phi = 1.2;
    CHECK_THROWS_AS(pack(disc<double>(30.0), sizes, o), error);
  }
}

namespace {

// Cavities: at the points of a grid of spacing `step` within r < r_max, the distance to
// the nearest particle surface (the radius of the largest empty disc centred there).
// Returns the largest, and the share of the points where it exceeds `fits`.
struct cavities {
  double largest = 0, share = 0;
};
cavities cavity_statistics(const particles<S2>& p, double r_max, double step, double fits) {
  double rmax = 0;
  for (beamdem::index_t i = 0; i < p.size(); ++i) rmax = std::max(rmax, double(p.radius(i)));
  const double cell = 4 * rmax, lo = -r_max - cell;
  const int nc = int(std::ceil(2 * (r_max + cell) / cell)) + 1;
  std::vector<std::vector<beamdem::index_t>> bucket(static_cast<std::size_t>(nc * nc));
  auto at = [&](double v) { return std::clamp(int((v - lo) / cell), 0, nc - 1); };
  for (beamdem::index_t i = 0; i < p.size(); ++i)
    bucket[static_cast<std::size_t>(at(p.x(1, i)) * nc + at(p.x(0, i)))].push_back(i);
  double worst = 0;
  long points = 0, open = 0;
  for (double y = -r_max; y <= r_max; y += step)
    for (double x = -r_max; x <= r_max; x += step) {
      if (x * x + y * y > r_max * r_max) continue;
      double d = 1e300;
      for (int cy = std::max(0, at(y) - 1); cy <= std::min(nc - 1, at(y) + 1); ++cy)
        for (int cx = std::max(0, at(x) - 1); cx <= std::min(nc - 1, at(x) + 1); ++cx)
          for (const beamdem::index_t i : bucket[static_cast<std::size_t>(cy * nc + cx)])
            d = std::min(d, std::hypot(x - p.x(0, i), y - p.x(1, i)) - double(p.radius(i)));
      worst = std::max(worst, std::min(d, cell));
      ++points;
      open += d > fits;
    }
  return {worst, double(open) / double(points)};
}

}  // namespace

TEST_CASE("compress, then deflate: same fraction, no cavity a particle fits in", "[pack][deflate]") {
  // Below jamming (0.82 in 2D) a packing relaxed to zero overlap keeps the density
  // fluctuations of its random start: cavities a few particles wide. Packed near
  // jamming (0.835) and deflated to 0.82, the structure is that of a jammed packing,
  // whose cavities are smaller than a mean particle (rattler holes). 6,000 discs also
  // under the sanitizer: at 3,000 the wall layers are a third of the disc.
  const double n = 6000;
  const radius_distribution<double> sizes(1.0, 0.3);
  const disc<double> body(disc_radius(n, sizes, 0.82, 0), 0);
  pack_options<double> o;
  o.seed = 4;
  const auto plain = pack(body, sizes, o);
  o.compress_phi = 0.835;
  pack_report<double> rep;
  const auto p = pack(body, sizes, o, &rep);
  check_packing(p, body, 0.82, 0.3);
  CHECK(p.size() == plain.size());
  // the same radii are drawn (the seed), inflated by (0.835 / 0.82)^(1/2) for the
  // compression and shrunk back
  const double r_in = 0.8 * body.radius();  // away from the looser wall layers
  // 6,000 discs, seed 4: largest 1.25 against 0.87 mean radii; share of the points whose
  // empty disc exceeds 0.6 mean radii 9.4e-4 against 9.4e-5
  const auto c_plain = cavity_statistics(plain, r_in, 0.1, 0.6), c_deflated = cavity_statistics(p, r_in, 0.1, 0.6);
  INFO("largest cavity / mean radius: plain " << c_plain.largest << ", deflated " << c_deflated.largest
                                             << "; share above 0.6: plain " << c_plain.share << ", deflated " << c_deflated.share);
  CHECK(c_deflated.largest < 1.0);  // no cavity holds a mean particle
  CHECK(c_deflated.largest < c_plain.largest);
  CHECK(c_deflated.share < 0.3 * c_plain.share);
  CHECK_THROWS_WITH(pack(body, sizes, [] { pack_options<double> b; b.compress_phi = 0.8; return b; }()),
                    Catch::Contains("compress_phi = 0.8") && Catch::Contains("[target_phi = 0.82"));
  pack_options<double> jam;  // a compression beyond jamming names compress_phi, not the target
  jam.compress_phi = 0.93;
  CHECK_THROWS_WITH(pack(disc<double>(30.0), sizes, jam), Catch::Contains("compress_phi = 0.93 is not reachable"));
}

TEST_CASE("the progress hook: stages in order, fraction and clock non-decreasing, the report's phi at the end",
          "[pack][progress]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  const disc<double> body(30.0, 0.2);
  for (const double compress : {0.0, 0.83}) {
    pack_options<double> o;
    o.seed = 11;
    o.compress_phi = compress;
    pack_report<double> quiet_rep, rep;
    const auto quiet = pack(body, sizes, o, &quiet_rep);
    std::vector<pack_progress> calls;
    o.progress = [&](const pack_progress& pp) { calls.push_back(pp); };
    o.progress_seconds = 0;  // every 16 iterations
    const auto p = pack(body, sizes, o, &rep);
    INFO("compress_phi " << compress << ", " << calls.size() << " calls, " << rep.stages << " stages");
    REQUIRE(calls.size() >= 3);
    for (std::size_t k = 1; k < calls.size(); ++k) {
      CHECK(calls[k].stage >= calls[k - 1].stage);
      CHECK(calls[k].seconds >= calls[k - 1].seconds);
      CHECK(calls[k].fraction >= calls[k - 1].fraction);
      CHECK(calls[k].iterations >= calls[k - 1].iterations);
      CHECK((calls[k].final_stage || !calls[k - 1].final_stage));
    }
    CHECK(calls.front().stage == 1);
    CHECK(calls.front().fraction < 0.1);
    for (std::size_t k = 0; k + 1 < calls.size(); ++k) {
      CHECK(!calls[k].done);
      CHECK(calls[k].fraction < 1);
      CHECK(calls[k].phi_goal == Approx(compress > 0 ? compress : default_target_phi<2>));
    }
    const pack_progress& last = calls.back();
    CHECK(last.done);
    CHECK(last.fraction == 1);
    CHECK(last.stage == rep.stages);
    CHECK(last.phi == rep.phi);  // bit for bit: the same sum
    CHECK(last.phi_goal == Approx(default_target_phi<2>));
    CHECK(last.iterations == rep.iterations);
    CHECK(std::count_if(calls.begin(), calls.end(), [](const pack_progress& c) { return c.final_stage; }) >= 2);
    // the hook changes nothing in the packing
    REQUIRE(p.size() == quiet.size());
    CHECK((p.x.array() == quiet.x.array()).all());
    CHECK((p.radius == quiet.radius).all());
    CHECK(rep.iterations == quiet_rep.iterations);
    CHECK(rep.phi == quiet_rep.phi);
  }
}
