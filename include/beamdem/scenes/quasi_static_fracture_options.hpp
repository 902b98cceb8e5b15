// beamdem/scenes/quasi_static_fracture_options.hpp: the parameters of the sequentially
// linear fracture path (scenes/quasi_static_fracture.hpp), one broken bond, and the
// result of a run.
#pragma once

#include <beamdem/core/space.hpp>
#include <beamdem/laws/failure.hpp>

#include <functional>
#include <string>
#include <vector>

namespace beamdem {

/// When quasi_static_fracture factorises K anew.
enum class refactor_policy {
  when_it_pays,  ///< reuse the factor (backend.update) until a solve costs more than the mean since the factorisation
  on_cg_limit,   ///< reuse the factor until the backend gives up on it (reused_factor: CG above max_iterations)
  every_event    ///< factorise K after every step (the reference the benchmark compares with)
};

struct quasi_static_fracture_result;

struct quasi_static_fracture_options {
  /// "max_tensile_stress" (sigma / sigma_f), "tensile_shear" (and tau / tau_f) or
  /// "local_tensile_stress" (n . sigma_b . n / sigma_f on a halo of bonds), as laws/failure.hpp
  std::string criterion = "max_tensile_stress";
  double sigma_f = 0;          ///< beam tensile strength (Pa), > 0 (local: the local stress's)
  double tau_f = 0;            ///< beam shear strength (Pa), > 0 with tensile_shear
  double phi = 0;              ///< local: solid fraction of the body, (0, 1]; the disc's own when 0 there
  double thickness = 1;        ///< local, 2D: depth of the discs' volumes (m); the disc's h there
  int smoothing = 3;           ///< local: bond rings of the stress halo, [0, 8]
  std::vector<double> factor;  ///< empty, or one strength factor per bond (weibull_factors)
  double tolerance = 0;        ///< [0, 1): bonds with r >= (1 - tolerance) r_max break in the same step
  double stop_fraction = 0.5;  ///< (0, 1): stop once a step's load is below stop_fraction F_max after bonds broke
  long max_events = 1000000;   ///< steps (linear solves that break bonds)
  double floating_stiffness = 1e-8;  ///< tie of a loose fragment's dofs / mean diagonal of K
  refactor_policy refactor = refactor_policy::when_it_pays;
  double residual_limit = 1e-6;  ///< ||g_free|| / F allowed at every step
  double energy_limit = 1e-6;    ///< |U - F delta / 2| / U allowed at every step
  /// Called after every step with the result so far (its events, F_max, steps, seconds):
  /// progress, and logs written as the run goes. Empty: none, at no cost.
  std::function<void(const quasi_static_fracture_result&)> progress;
};

/// One broken bond.
struct quasi_static_fracture_event {
  long step = 0;       ///< the linear solve that found it (several bonds may share one)
  double delta = 0;    ///< approach of the two platen groups (m) at which it broke
  double F = 0;        ///< load (N) then: (F_b - F_a) / 2, the mean of the two reactions along x
  index_t bond = 0;
  failure_mode mode = failure_mode::none;
  double x = 0, y = 0; ///< the bond's midpoint at rest (m)
};

struct quasi_static_fracture_result {
  std::vector<quasi_static_fracture_event> events;
  long steps = 0;            ///< linear solves that broke bonds
  double F_max = 0;          ///< peak load (N)
  double delta_at_peak = 0;  ///< approach there (m)
  double sigma_BTS = 0;      ///< F_max / (pi R h) (Pa; 0 without a disc)
  bool split = false;        ///< no chain of unbroken bonds links the two groups
  bool dropped = false;      ///< a step's load fell below stop_fraction F_max
  bool unloaded = false;     ///< no bond was loaded towards its strength (every ratio <= 0)
  double crack_length = 0;   ///< fraction of the 0.05 R bins along the loaded diameter with a broken bond within |y| <= 0.1 R
  double worst_residual = 0; ///< max over the steps of ||g_free|| / F
  double worst_energy = 0;   ///< max over the steps of |U - F delta / 2| / U
  double worst_balance = 0;  ///< max over the steps of |F_a + F_b| / F
  long floating = 0;         ///< free particles tied because they came loose (at the end)
  int refactorizations = 0;  ///< factorisations of K
  int reused_solves = 0;     ///< solves by CG on an older factor
  long cg_iterations = 0;    ///< CG iterations over all reused solves
  std::string solver;        ///< the backend's name
  /// Wall times (s): the factorisations asked for, the solves (CG, and any factorisation
  /// reused_factor does itself when CG runs too long), and the whole run.
  double factor_seconds = 0, solve_seconds = 0, seconds = 0;
};

}  // namespace beamdem
