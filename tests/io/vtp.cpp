// Tests for io/vtp.hpp and io/pvd.hpp: the file structure is read back here byte by
// byte (array sizes, offsets, values against closed forms); scripts/check_vtp.py reads
// the same files with VTK's own reader (the "[reader]" case writes them).
#include <beamdem/io/pvd.hpp>
#include <beamdem/io/vtp.hpp>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#if defined(BEAMDEM_WITH_ZLIB)
#include <zlib.h>
#endif

using namespace beamdem;
namespace fs = std::filesystem;

namespace {

/// A bonded cluster: a 3 x 3 square (2D) or a 2 x 2 x 2 cube (3D) of unit spacing,
/// bonds between nearest neighbours (12 in both), the displacement a uniform strain.
template <int D>
struct cluster {
  using Sp = space<D, double>;
  particles<Sp> ref, p;
  std::vector<bond_pair> pairs;
  cluster() {
    const int m = D == 2 ? 3 : 2;
    const int n = D == 2 ? 9 : 8;
    for (int k = 0; k < n; ++k) {
      typename Sp::vector x;
      x(0) = k % m, x(1) = (k / m) % m;
      if constexpr (D == 3) x(2) = k / (m * m);
      ref.add(x, 0.5, 1000.0, k % 2);
    }
    p = ref;
    for (int k = 0; k < n; ++k) {
      p.x.col(k) *= 1.01;  // displacement 0.01 x
      p.v.col(k).setConstant(0.5 * k);
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if ((ref.x.col(i) - ref.x.col(j)).norm() < 1.01) pairs.push_back({i, j});
  }
  /// The closed-form tensor field of the reader test: all six components distinct.
  static Eigen::Matrix<double, D, D> sigma(const typename Sp::vector& x) {
    Eigen::Matrix3d s;
    const double X = x(0), Y = x(1), Z = D == 3 ? x(D - 1) : 0.0;
    s << 1 + X, 0.4 + X * Y, 0.6 + X * Z, 0.4 + X * Y, 2 + Y, 0.5 + Y * Z, 0.6 + X * Z, 0.5 + Y * Z, 3 + Z;
    return s.topLeftCorner<D, D>();
  }
  io::vtp_writer<Sp> writer(double t, int step) const {
    io::vtp_writer<Sp> w;
    std::vector<Eigen::Matrix<double, D, D>> s;
    for (beamdem::index_t i = 0; i < p.size(); ++i) s.push_back(sigma(p.x.col(i)));
    std::vector<double> fn, ratio, t_break;
    std::vector<bool> broken;
    for (const auto& b : pairs) {
      fn.push_back((p.x.col(b[0]) - p.x.col(b[1])).norm());  // the bond's length: checkable from the points
      ratio.push_back(0.1 * (b[0] + b[1]));
      broken.push_back((b[0] + b[1]) % 3 == 0);
      t_break.push_back(broken.back() ? 1e-3 * b[0] : -1.0);
    }
    w.points(p, ref).point_tensor("zhou_stress", s, io::with_principal);
    w.bonds(pairs).cell_scalar("normal_force", fn).cell_scalar("criterion_ratio", ratio);
    w.cell_scalar("broken", broken).cell_scalar("breaking_time", t_break);
    w.field("time", t).field("load", 2.5 * t).field("step", step);
    return w;
  }
};

struct array_tag {
  std::string type, name;
  int components = 0;
  std::size_t offset = 0;
};

/// The DataArray tags of a raw appended file and the appended block (after the '_').
struct parsed {
  std::vector<array_tag> tags;
  std::string header, data;
  explicit parsed(const std::string& s) {
    const std::string mark = "<AppendedData encoding=\"raw\">";
    const auto a = s.find(mark);
    REQUIRE(a != std::string::npos);
    const auto u = s.find('_', a + mark.size());
    header = s.substr(0, a);
    const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
    REQUIRE(s.size() >= u + 1 + tail.size());
    REQUIRE(s.substr(s.size() - tail.size()) == tail);
    data = s.substr(u + 1, s.size() - tail.size() - u - 1);
    const std::regex re("<DataArray type=\"(\\w+)\" Name=\"([^\"]*)\" NumberOfComponents=\"(\\d+)\""
                        "(?: NumberOfTuples=\"\\d+\")? format=\"appended\" offset=\"(\\d+)\"/>");
    for (std::sregex_iterator it(header.begin(), header.end(), re), end; it != end; ++it)
      tags.push_back({(*it)[1], (*it)[2], std::stoi((*it)[3]), std::stoul((*it)[4])});
  }
  const array_tag& tag(const std::string& name) const {
    for (const auto& t : tags)
      if (t.name == name) return t;
    FAIL("no array " << name);
    return tags.front();
  }
  std::uint64_t bytes(const array_tag& t) const {
    std::uint64_t n;
    std::memcpy(&n, data.data() + t.offset, 8);
    return n;
  }
  std::vector<double> values(const std::string& name) const {
    const auto& t = tag(name);
    const std::uint64_t n = bytes(t);
    const char* b = data.data() + t.offset + 8;
    std::vector<double> v;
    auto read = [&]<class T>(T) {
      REQUIRE(n % sizeof(T) == 0);
      for (std::uint64_t k = 0; k < n / sizeof(T); ++k) {
        T x;
        std::memcpy(&x, b + k * sizeof(T), sizeof(T));
        v.push_back(double(x));
      }
    };
    if (t.type == "Float64") read(double{});
    else if (t.type == "Int64") read(std::int64_t{});
    else if (t.type == "Int32") read(std::int32_t{});
    else if (t.type == "UInt8") read(std::uint8_t{});
    else FAIL("unexpected type " << t.type);
    return v;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("beamdem_test_io_vtp_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("vtp_writer: sizes, offsets and values read back byte by byte", "[io][vtp]", ((int D), D), 2, 3) {
  const cluster<D> c;
  const beamdem::index_t n = c.p.size();
  const std::size_t m = c.pairs.size();
  REQUIRE(m == 12);
  const parsed f(c.writer(0.25, 7).str());
  CHECK(f.header.find("NumberOfPoints=\"" + std::to_string(n) + "\"") != std::string::npos);
  CHECK(f.header.find("NumberOfLines=\"12\"") != std::string::npos);
  CHECK(f.header.find("header_type=\"UInt64\"") != std::string::npos);
  CHECK(f.header.find("Tensors=\"zhou_stress\"") != std::string::npos);

  // offsets tile the appended block exactly: each is the previous one plus 8 + its bytes
  const std::map<std::string, std::size_t> size_of{{"Float64", 8}, {"Int64", 8}, {"Int32", 4}, {"UInt8", 1}};
  std::map<std::string, std::size_t> tuples{{"time", 1}, {"load", 1}, {"step", 1}, {"connectivity", 2 * m}, {"offsets", m},
                                            {"normal_force", m}, {"criterion_ratio", m}, {"broken", m}, {"breaking_time", m}};
  std::size_t at = 0;
  for (const auto& t : f.tags) {
    CHECK(t.offset == at);
    const std::size_t expect = (tuples.count(t.name) ? tuples[t.name] : std::size_t(n)) * t.components * size_of.at(t.type);
    INFO(t.name);
    CHECK(f.bytes(t) == expect);
    at = t.offset + 8 + f.bytes(t);
  }
  CHECK(at == f.data.size());
  CHECK(f.tags.size() == 3 + 7 + 4 + 1 + 2);  // fields, point data (id radius group velocity displacement tensor principal), cells, Points, lines

  const auto x = f.values("Points"), s = f.values("zhou_stress"), pr = f.values("zhou_stress_principal");
  const auto u = f.values("displacement"), conn = f.values("connectivity"), off = f.values("offsets");
  for (beamdem::index_t i = 0; i < n; ++i) {
    const auto xi = c.p.x.col(i);
    for (int d = 0; d < 3; ++d) {
      CHECK(x[3 * i + d] == (d < D ? xi(d) : 0.0));
      CHECK(u[3 * i + d] == Approx(d < D ? 0.01 * c.ref.x(d, i) : 0.0).margin(1e-15));
    }
    const auto sig = cluster<D>::sigma(xi);
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) CHECK(s[9 * i + 3 * r + q] == (r < D && q < D ? sig(r, q) : 0.0));
    // principal values: roots of the characteristic polynomial, largest first
    std::vector<double> ev(pr.begin() + D * i, pr.begin() + D * (i + 1));
    CHECK(ev[0] >= ev[1]);
    if constexpr (D == 2) {
      const double a = sig(0, 0), b = sig(0, 1), cc = sig(1, 1);
      const double mid = (a + cc) / 2, rad = std::hypot((a - cc) / 2, b);
      CHECK(ev[0] == Approx(mid + rad).epsilon(1e-12));
      CHECK(ev[1] == Approx(mid - rad).epsilon(1e-12));
    } else {
      CHECK(ev[1] >= ev[2]);
      CHECK(ev[0] + ev[1] + ev[2] == Approx(sig.trace()).epsilon(1e-12));
      CHECK(ev[0] * ev[1] * ev[2] == Approx(sig.determinant()).epsilon(1e-10));
      for (const double l : ev) CHECK(std::abs((sig - l * Eigen::Matrix3d::Identity()).determinant()) < 1e-9 * std::pow(sig.norm(), 3));
    }
  }
  for (std::size_t b = 0; b < m; ++b) {
    CHECK(conn[2 * b] == c.pairs[b][0]);
    CHECK(conn[2 * b + 1] == c.pairs[b][1]);
    CHECK(off[b] == double(2 * (b + 1)));
    CHECK(f.values("broken")[b] == ((c.pairs[b][0] + c.pairs[b][1]) % 3 == 0 ? 1 : 0));
  }
  CHECK(f.values("time") == std::vector<double>{0.25});
  CHECK(f.values("step") == std::vector<double>{7});
  CHECK(f.values("id")[n - 1] == n - 1);
}

TEST_CASE("vtp_writer: atomic write, errors name the path and the sizes", "[io][vtp]") {
  const cluster<2> c;
  const fs::path d = scratch("atomic");
  const std::string path = (d / "a.vtp").string();
  auto w = c.writer(0, 0);
  w.write(path);
  CHECK(slurp(path) == w.str());
  std::vector<fs::path> left;
  for (const auto& e : fs::directory_iterator(d)) left.push_back(e.path().filename());
  CHECK(left == std::vector<fs::path>{"a.vtp"});

  // a folder that does not exist: the error names the path, nothing is left behind
  const std::string bad = (d / "missing" / "b.vtp").string();
  CHECK_THROWS_WITH(w.write(bad), Catch::Contains(bad));
  // a size mismatch names the array and both counts, and leaves the old file intact
  w.cell_scalar("broken", std::vector<int>{1, 0});
  CHECK_THROWS_WITH(w.write(path), Catch::Contains("'broken' has 2 values for 12 bonds") && Catch::Contains(path));
  w.point_scalar("radius", std::vector<double>{1.0});
  CHECK_THROWS_WITH(w.write(path), Catch::Contains("'radius' has 1 values for 9 points"));
  CHECK(slurp(path) == c.writer(0, 0).str());
  CHECK_THROWS_WITH(w.point_scalar("a\"b", std::vector<double>{}), Catch::Contains("must not contain"));
  io::vtp_writer<space<2, double>> e;
  e.points(c.p).bonds({{0, 9}});
  CHECK_THROWS_WITH(e.write(path), Catch::Contains("bond end = 9 is out of range [0, 9)"));
  if constexpr (!io::vtp_zlib_available)
    CHECK_THROWS_WITH(c.writer(0, 0).write(path, {.compress = true}), Catch::Contains("needs zlib"));
  CHECK_THROWS_WITH(c.writer(0, 0).write(path, {.compress = true, .level = 0}), Catch::Contains("level = 0 must lie in [1, 9]"));
  fs::remove_all(d);
}

TEST_CASE("vtp_writer: a float space writes its values exactly as Float64", "[io][vtp]") {
  using Sp = space<3, float>;
  particles<Sp> p;
  p.add(Sp::vector(0.1f, 0.2f, 0.3f), 0.05f, 1000.f);
  p.add(Sp::vector(0.2f, 0.2f, 0.3f), 0.05f, 1000.f, 1);
  std::vector<Eigen::Matrix3f> s(2, Eigen::Matrix3f::Identity() * 0.1f);
  io::vtp_writer<Sp> w;
  w.points(p).point_tensor("s", s, io::with_principal).bonds({{0, 1}});
  w.point_scalar("r", p.radius).cell_vector("moment", std::vector<Sp::vector>{Sp::vector(1, 2, 3)});
  const parsed f(w.str());
  CHECK(f.values("Points")[0] == double(0.1f));
  CHECK(f.values("r")[1] == double(0.05f));
  CHECK(f.values("s_principal") == std::vector<double>(6, double(0.1f)));
  CHECK(f.values("moment") == std::vector<double>{1, 2, 3});
  CHECK(f.values("group") == std::vector<double>{0, 1});
}

#if defined(BEAMDEM_WITH_ZLIB)
TEST_CASE("vtp_writer: zlib blocks decompress to the raw arrays", "[io][vtp]") {
  const cluster<3> c;
  const auto w = c.writer(1, 1);
  const parsed raw(w.str());
  const std::string z = w.str({.compress = true});
  const auto a = z.find('_', z.find("<AppendedData"));
  const char* data = z.data() + a + 1;
  for (const auto& t : raw.tags) {
    const std::regex re("Name=\"" + t.name + "\"[^/]*offset=\"(\\d+)\"");
    std::smatch mt;
    REQUIRE(std::regex_search(z, mt, re));
    std::uint64_t h[3];
    std::memcpy(h, data + std::stoul(mt[1]), sizeof h);
    const std::uint64_t n = raw.bytes(t);
    INFO(t.name);
    REQUIRE(h[0] == (n + 32767) / 32768);
    CHECK(h[2] == n % 32768);
    std::string out;
    std::size_t pos = std::stoul(mt[1]) + 8 * (3 + h[0]);
    for (std::uint64_t b = 0; b < h[0]; ++b) {
      std::uint64_t cs;
      std::memcpy(&cs, data + std::stoul(mt[1]) + 8 * (3 + b), 8);
      std::string buf(32768, '\0');
      uLongf len = buf.size();
      REQUIRE(uncompress(reinterpret_cast<Bytef*>(buf.data()), &len, reinterpret_cast<const Bytef*>(data + pos), cs) == Z_OK);
      out.append(buf.data(), len);
      pos += cs;
    }
    CHECK(out == raw.data.substr(t.offset + 8, n));
  }
}
#endif

TEST_CASE("pvd_series: the index lists every snapshot written, atomically", "[io][pvd]") {
  const cluster<2> c;
  const fs::path d = scratch("pvd");
  io::pvd_series s((d / "run.pvd").string());
  for (int k = 0; k < 3; ++k) {
    s.write(0.5 * k, c.writer(0.5 * k, k));
    const std::string idx = slurp(d / "run.pvd");
    CHECK(idx == s.str());
    for (int j = 0; j < 3; ++j)
      CHECK((idx.find("file=\"run_00000" + std::to_string(j) + ".vtp\"") != std::string::npos) == (j <= k));
  }
  CHECK(slurp(d / "run.pvd").find("timestep=\"0.5\"") != std::string::npos);
  CHECK_THROWS_WITH(s.write(1.0, c.writer(1, 3)), Catch::Contains("time = 1 must be > the previous snapshot's time 1"));
  CHECK_THROWS_WITH(s.add(2.0, (d / "none.vtp").string()), Catch::Contains("none.vtp' does not exist"));
  CHECK_THROWS_WITH(io::pvd_series("x.vtp"), Catch::Contains("must end in .pvd"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    ++files;
    CHECK(e.path().extension() != ".tmp");
  }
  CHECK(files == 4);  // the index and 3 snapshots: the refused one was never written
  fs::remove_all(d);
}

// Writes the files scripts/check_vtp.py reads with VTK (tests/CMakeLists.txt runs this
// case with BEAMDEM_VTP_READER_DIR set, then the script); without the variable it does nothing.
TEST_CASE("vtp_writer: files for the reader test", "[.reader]") {
  const char* dir = std::getenv("BEAMDEM_VTP_READER_DIR");
  if (!dir) return;
  const fs::path d(dir);
  fs::remove_all(d);
  fs::create_directories(d);
  cluster<2>{}.writer(0, 0).write((d / "cluster_2d.vtp").string());
  cluster<3>{}.writer(0, 0).write((d / "cluster_3d.vtp").string());
  if constexpr (io::vtp_zlib_available) cluster<3>{}.writer(0, 0).write((d / "cluster_3d_zlib.vtp").string(), {.compress = true});
  io::pvd_series s((d / "series.pvd").string());
  for (int k = 0; k < 3; ++k) s.write(0.5 * k, cluster<2>{}.writer(0.5 * k, k));
}
