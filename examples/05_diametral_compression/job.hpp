// examples/05_diametral_compression/job.hpp: what the main job's translation units share:
// the parsed command line and the progress bar. main.cpp parses the options;
// run.hpp runs the test, instantiated once per dimension and scalar (run_2f.cpp, run_2d.cpp,
// run_3f.cpp, run_3d.cpp), which packs and solves in scene_<D><f|d>.cpp (3D: solve in
// solve_3<f|d>.cpp; scene.hpp); fracture.hpp
// loads it to failure (fracture_<D>.cpp, with contacts fracture_<D>c.cpp). These splits keep
// each translation unit's compile under a minute and 1.5 GB (docs/build-cost.md).
#pragma once

#include <beamdem/io/json.hpp>
#include <beamdem/scenes/presets.hpp>

#include <algorithm>
#include <functional>
#include <cstdio>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace job {

namespace bd = beamdem;

struct args {
  bd::presets::plan plan;  ///< the calibrated preset with the command line's options
  std::string reading = "fit";  ///< the estimator behind the summary's headline keys: fit or halo
  std::vector<double> halo_sweep;         ///< extra halo ratios evaluated on the same equilibrium
  std::vector<double> halo_height_sweep;  ///< extra 3D halo heights h_h / h, same equilibrium
  bool full = false, plot = true, vtk = true;
  bool to_failure = false, contacts = false;
  bool single = false;  ///< --float: the whole test in single precision
  double sigma_f = 2e7, weibull_m = 0, rate = 2e-5;
  std::string criterion = "beam";
  std::string backend = "eigen";  ///< --solver cholmod, gamg: the direct path's linear solver backend
  long stop_after = 0;
  int smoothing = 3;
  std::string out = "out/diametral_compression", json;
  std::string command_line;  ///< the program and its arguments, as typed (provenance)
  const bd::diametral_compression_options& o() const { return plan.p.options; }
  const bd::reading_options& ro() const { return plan.p.reading; }
};

/// A progress bar with ETA on stderr (redrawn in place on a terminal, a line per 10 %
/// otherwise).
class progress_bar {
public:
  explicit progress_bar(std::string label) : label_(std::move(label)), tty_(isatty(2)) {}
  void update(double frac, double seconds, const std::string& extra) {
    frac = std::clamp(frac, 0.0, 1.0);
    const int width = 30, fill = static_cast<int>(frac * width + 0.5);
    const double eta = frac > 0.02 ? seconds * (1 - frac) / frac : -1;
    char eta_s[32];
    if (eta < 0) std::snprintf(eta_s, sizeof eta_s, "--");
    else std::snprintf(eta_s, sizeof eta_s, "%.0f s", eta);
    if (!tty_ && frac < 1 && static_cast<int>(frac * 10) == last_decile_) return;
    last_decile_ = static_cast<int>(frac * 10);
    std::fprintf(stderr, "%s%s [%s%s] %3.0f%%  %.0f s, ETA %s  %s%s", tty_ ? "\r" : "", label_.c_str(),
                 std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), 100 * frac, seconds, eta_s,
                 extra.c_str(), tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void done() {
    if (tty_) std::fprintf(stderr, "\n");
  }

private:
  std::string label_;
  bool tty_;
  int last_decile_ = -1;
};

/// Packs and bonds the test (presets::build) and prints what it built (scene.hpp).
template <class Sp>
std::unique_ptr<bd::diametral_compression<Sp>> pack(const args& a, bd::presets::build_report<typename Sp::scalar>& rep);
/// Solves the test to equilibrium with a progress bar and prints the balance (scene.hpp);
/// backend "cholmod" runs the direct path on solvers/cholmod.hpp, "gamg" on solvers/petsc.hpp
/// (when built with them).
template <class Sp>
bd::diametral_compression_result solve(bd::diametral_compression<Sp>& test, const std::string& backend);

/// The direct path on CHOLMOD (cholmod/on.cpp where the component is found, else
/// cholmod/off.cpp, which says how to get it): the one unit that needs CHOLMOD's headers.
template <class Sp>
bd::diametral_compression_result solve_on_cholmod(bd::diametral_compression<Sp>& test,
                                                  const std::function<void(const bd::relax_progress&)>& progress);

/// The direct path on PETSc's CG with GAMG (petsc/on.cpp where the component is found,
/// else petsc/off.cpp): the one unit that needs PETSc's and MPI's headers.
template <class Sp>
bd::diametral_compression_result solve_on_petsc(bd::diametral_compression<Sp>& test,
                                                const std::function<void(const bd::relax_progress&)>& progress);

/// The test, packed, solved and read (run.hpp); 0 on success.
template <int D, class T>
int run(const args& a);

/// The run to failure of the solved test (fracture.hpp), its keys added to js.
template <int D>
void fracture(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js);
/// The same with contacts between broken pairs (its own translation unit, fracture_<D>c.cpp).
template <int D>
void fracture_contacts(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js);

}  // namespace job
