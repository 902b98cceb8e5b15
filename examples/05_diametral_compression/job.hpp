// examples/05_diametral_compression/job.hpp: what the main job's translation units share:
// the parsed command line and the progress bar. main.cpp parses the options;
// run.hpp runs the test, instantiated once per dimension and scalar (run_2f.cpp, run_2d.cpp,
// run_3f.cpp, run_3d.cpp), which packs and solves in scene_<D><f|d>.cpp (3D: solve in
// solve_3<f|d>.cpp; scene.hpp); fracture.hpp
// loads it to failure (fracture_<D>.cpp, with contacts fracture_<D>c.cpp). These splits keep
// each translation unit's compile under a minute and 1.5 GB (docs/build-cost.md).
#pragma once

#include <beamdem/io/json.hpp>
#include <beamdem/laws/parallel_bond.hpp>
#include <beamdem/scenes/presets.hpp>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <functional>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace job {

namespace bd = beamdem;

/// --law bpm: the parallel bond's parameters, given (--E_c, --kn_over_ks, --bond-lambda) or
/// calibrated on a sample of the run's packing for E_M, nu_M (bpm.hpp, bpm_2.cpp: calibrate_bpm).
struct bpm_choice {
  double E_c = 0, lambda = 1, kn_over_ks = 0;
  bool calibrated = false;
  double E_M_check = 0, nu_M_check = 0;  ///< the virtual test at the returned parameters
  long long sample_particles = 0;
  int tests = 0;
  double seconds = 0;
};

struct args {
  bd::presets::plan plan;  ///< the calibrated preset with the command line's options
  std::string law = "beam";  ///< --law: beam (cohesive_beam) or bpm (parallel_bond)
  bpm_choice bpm;            ///< --law bpm: the parallel bond
  std::string reading = "fit";  ///< the estimator behind the summary's headline keys: fit or halo
  std::vector<double> halo_sweep;         ///< extra halo ratios evaluated on the same equilibrium
  std::vector<double> halo_height_sweep;  ///< extra 3D halo heights h_h / h, same equilibrium
  bool full = false, plot = true, vtk = true;
  bool vtk_halo = false;  ///< --vtk-halo: the halo arrays in the .vtp files at any size
  long snapshots = 10;    ///< --snapshots K: a fracture.pvd snapshot every K points of the loading curve (0: none)
  bool to_failure = false, contacts = false;
  bool single = false;  ///< --float: the whole test in single precision
  double sigma_f = 2e7, weibull_m = 0, rate = 2e-5;
  std::string criterion = "beam";
  std::string backend = "eigen";  ///< --solver cholmod, gamg: the direct path's linear solver backend
  long stop_after = 0;
  long checkpoint_every = 0;  ///< --checkpoint K: OUT/checkpoint.bmds every K points of the loading curve (0: none)
  std::string resume;         ///< --resume FILE: continue the run to failure from this checkpoint
  int smoothing = 3;
  std::string out = "out/diametral_compression", json;
  std::string command_line;  ///< the program and its arguments, as typed (provenance)
  const bd::diametral_compression_options& o() const { return plan.p.options; }
  const bd::reading_options& ro() const { return plan.p.reading; }
};

using clock_type = std::chrono::steady_clock;
inline double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

/// What the .vtp files of a state need beside the scene (snapshot.hpp): the halo of the
/// reading, the measured solid fraction and the thickness (2D volumes).
struct snapshot_inputs {
  bd::halo_shape halo;
  double phi = 1;
  double thickness = 1;
};

/// Set by SIGTERM or SIGINT during the run to failure (catch_stop_signals); the loading
/// loop checks it at every point of the loading curve and stops with `interrupted`.
inline volatile std::sig_atomic_t stop_signal = 0;
inline void note_stop_signal(int sig) { stop_signal = sig; }
/// From here on SIGTERM and SIGINT stop the run between two steps, after its files are
/// written (before, the default action ends the process: every file is written
/// atomically, so what is on disk stays complete).
inline void catch_stop_signals() {
  std::signal(SIGTERM, note_stop_signal);
  std::signal(SIGINT, note_stop_signal);
}

/// The run to failure stopped on a signal, after writing what it had.
struct interrupted : std::runtime_error {
  int signal;
  explicit interrupted(int sig) : std::runtime_error("stopped by signal " + std::to_string(sig)), signal(sig) {}
};

/// --progress: progress on stderr even when it is not a terminal (a line per 10 %, or
/// per 10 s of a stage without a fraction); without it progress is drawn only on a
/// terminal, so logs and pipes get the results alone.
inline bool progress_forced = false;
inline bool progress_shown() {
  static const bool tty = isatty(2);
  return tty || progress_forced;
}

/// A progress bar with elapsed time and ETA on stderr (redrawn in place on a terminal, a
/// line per 10 % otherwise, with --progress).
class progress_bar {
public:
  explicit progress_bar(std::string label) : label_(std::move(label)), tty_(isatty(2)) {}
  void update(double frac, double seconds, const std::string& extra) {
    if (!progress_shown()) return;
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
    drawn_ = true;
  }
  void done() {
    if (tty_ && drawn_) std::fprintf(stderr, "\n");
  }

private:
  std::string label_;
  bool tty_;
  bool drawn_ = false;
  int last_decile_ = -1;
};

/// The elapsed time of a stage that reports no fraction of its own (packing and bonding,
/// the stress reading): redrawn every second on a terminal, a line every 10 s otherwise
/// (with --progress), and the stage's total when it ends (scope exit).
class stage_ticker {
public:
  explicit stage_ticker(std::string label) : label_(std::move(label)), t0_(clock_type::now()) {
    if (!progress_shown()) return;
    worker_ = std::thread([this] {
      const bool tty = isatty(2);
      std::unique_lock<std::mutex> lk(m_);
      for (long k = 1; !cv_.wait_for(lk, std::chrono::seconds(1), [this] { return stop_; }); ++k)
        if (tty || k % 10 == 0) {
          std::fprintf(stderr, "%s%s ... %.0f s%s", tty ? "\r" : "", label_.c_str(), seconds_since(t0_), tty ? "   " : "\n");
          std::fflush(stderr);
        }
    });
  }
  stage_ticker(const stage_ticker&) = delete;
  stage_ticker& operator=(const stage_ticker&) = delete;
  ~stage_ticker() {
    if (!worker_.joinable()) return;
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    cv_.notify_one();
    worker_.join();
    std::fprintf(stderr, "%s%s: %.1f s\n", isatty(2) ? "\r" : "", label_.c_str(), seconds_since(t0_));
  }

private:
  std::string label_;
  clock_type::time_point t0_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread worker_;
};

/// A progress_bar redrawn every second by a thread of its own while the caller is blocked
/// in a step that reports nothing while it runs (the factorisation): at elapsed / estimate,
/// at most 99 %, when the step has an estimate of its time, else at 0 with the elapsed
/// time alone. The caller draws the end after stop().
class bar_ticker {
public:
  bar_ticker(progress_bar& bar, double estimate, std::string extra)
      : bar_(bar), estimate_(estimate), extra_(std::move(extra)), t0_(clock_type::now()) {
    worker_ = std::thread([this] {
      std::unique_lock<std::mutex> lk(m_);
      do {
        const double t = seconds_since(t0_);
        bar_.update(estimate_ > 0 ? std::min(t / estimate_, 0.99) : 0.0, t, extra_);
      } while (!cv_.wait_for(lk, std::chrono::seconds(1), [this] { return stop_; }));
    });
  }
  bar_ticker(const bar_ticker&) = delete;
  bar_ticker& operator=(const bar_ticker&) = delete;
  ~bar_ticker() { stop(); }
  void stop() {
    if (!worker_.joinable()) return;
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    cv_.notify_one();
    worker_.join();
  }

private:
  progress_bar& bar_;
  double estimate_;
  std::string extra_;
  clock_type::time_point t0_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread worker_;
};

/// The packing's progress (pack_options::progress) as a bar, "packing" with phi against
/// the fraction the stages grow to and the stage's largest overlap against its tolerance,
/// then the elapsed time of the bonding that follows (stage_ticker) until end().
class pack_display {
public:
  void operator()(const bd::pack_progress& e) {
    if (!progress_shown()) return;
    if (!bar_) {  // the first call, or the next attempt after a packing that jammed
      ticker_.reset();
      bar_.emplace("packing");
    }
    char extra[128];
    std::snprintf(extra, sizeof extra, "phi %.3f -> %.3f, stage %d%s, overlap %.1e -> %.0e", e.phi, e.phi_goal,
                  e.stage, e.final_stage ? " (final)" : "", e.overlap, e.overlap_goal);
    bar_->update(e.fraction, e.seconds, e.done ? detail_done(e) : std::string(extra));
    if (e.done) {
      finish();
      ticker_.emplace("bonding");
    }
  }
  /// Ends the bar in place (before a note is printed).
  void finish() {
    if (bar_) bar_->done();
    bar_.reset();
  }
  void end() {
    finish();
    ticker_.reset();
  }

private:
  static std::string detail_done(const bd::pack_progress& e) {
    char s[96];
    std::snprintf(s, sizeof s, "phi %.4f, %d stages, %ld iterations", e.phi, e.stage, e.iterations);
    return s;
  }
  std::optional<progress_bar> bar_;
  std::optional<stage_ticker> ticker_;
};

/// The direct solver's phases (direct_static_options::progress) as bars: "assembly" at the
/// share of the bonds assembled, "analysis" (the ordering) and "factorisation" redrawn
/// every second while Eigen works, the factorisation with the backend's estimate of its
/// time as ETA where it gives one, then "solve" (one per Newton pass) with the residual
/// against the pass's target.
class solve_display {
public:
  void operator()(const bd::static_progress& e) {
    if (!progress_shown()) return;
    const bool blind = e.phase == bd::static_phase::analysis || e.phase == bd::static_phase::factorisation;
    if (!bar_) {
      bar_.emplace(bd::name_of(e.phase));
      extra_.clear();
      if (blind) {
        if (e.eta >= 0) extra_ = "estimate " + std::to_string(std::lround(e.eta)) + " s";
        ticker_.emplace(*bar_, e.eta, extra_);
        return;
      }
    }
    if (ticker_) ticker_.reset();  // joins its thread before this one draws
    if (e.phase == bd::static_phase::solve && e.residual > 0) {  // from the first residual on
      char extra[96];
      std::snprintf(extra, sizeof extra, "residual %.2e (target %.0e), %d iterations", e.residual, e.target, e.iteration);
      extra_ = extra;
    }
    // the end of a phase whose last report was at 100 % already: a second line only on a
    // terminal, where it redraws in place
    if (!(e.done && last_ >= 1 && !isatty(2))) bar_->update(e.fraction, e.seconds, extra_);
    last_ = e.fraction;
    if (e.done) {
      bar_->done();
      bar_.reset();
      last_ = 0;
    }
  }

private:
  std::optional<progress_bar> bar_;
  std::optional<bar_ticker> ticker_;
  std::string extra_;
  double last_ = 0;
};

/// The tests the main job runs: on beams (--law beam) in float or double, on parallel
/// bonds (--law bpm) in double.
template <int D, class T = double>
using beam_test = bd::diametral_compression<bd::space<D, T>>;
template <int D>
using bpm_test = bd::diametral_compression<bd::space<D, double>, bd::parallel_bond<bd::space<D, double>>>;

/// Calibrates a.bpm on a sample of a.plan's packing (bpm.hpp, bpm_2.cpp), unless E_c and
/// k_n / k_s are given; prints what it did. Throws beamdem::error when nu_M is out of reach.
void calibrate_bpm(args& a);

/// Packs and bonds the test (presets::build) and prints what it built (scene.hpp).
template <class Test>
std::unique_ptr<Test> pack(const args& a, bd::presets::build_report<typename Test::S>& rep);
/// Solves the test to equilibrium with a progress bar and prints the balance (scene.hpp);
/// backend "cholmod" runs the direct path on solvers/cholmod.hpp, "gamg" on solvers/petsc.hpp
/// (when built with them; beams only).
template <class Test>
bd::diametral_compression_result solve(Test& test, const std::string& backend);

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
template <class Test>
int run(const args& a);

/// The run to failure of the solved test (fracture.hpp), its keys added to js; throws
/// `interrupted` after writing its files when a stop signal arrives.
template <int D>
void fracture(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
              const snapshot_inputs& in);
/// The same with contacts between broken pairs (its own translation unit, fracture_<D>c.cpp).
template <int D>
void fracture_contacts(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
                       const snapshot_inputs& in);

}  // namespace job
