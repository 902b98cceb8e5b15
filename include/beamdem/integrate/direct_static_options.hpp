// beamdem/integrate/direct_static_options.hpp: the options, result and progress report of
// direct_static (integrate/direct_static.hpp), apart from the solver so that callers that
// only configure it (scenes/diametral_compression_options.hpp) need not see Eigen's
// sparse modules.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace beamdem {

/// The phases of a direct solve, in the order they run: the tangent's assembly (numbering
/// the dofs, finding floating clusters, the bonds' finite differences, the effects'
/// stiffness, the sparse matrix), the backend's symbolic analysis (its ordering; reported
/// only by a backend that offers analyse(K), such as eigen_ldlt; otherwise it is part of
/// the factorisation), the factorisation (with the rigid-body modes it is given), and the
/// Newton iterations' solves. With reuse_factor only the solve runs.
enum class static_phase { assembly, analysis, factorisation, solve };

/// What direct_static_options::progress sees. Each phase that runs is reported once with
/// done = false at its start, possibly again while it runs (assembly: every 16,384 bonds;
/// solve: after each Newton iteration), and once with done = true at its end.
///   - fraction: assembly, bonds assembled / bonds (the sparse matrix built after the last
///     bond is in the phase, not in the fraction); solve, log(r_0 / r) / log(r_0 / tol) of
///     the residual r (r_0 the first), clamped, non-decreasing; analysis and
///     factorisation, 0 at the start and 1 at the end (Eigen's factorisations report
///     nothing while they run).
///   - eta: seconds still to go in the phase, < 0 when there is no estimate. The
///     factorisation's comes from the backend's factor_seconds_estimate() (eigen_ldlt: the
///     multiply-adds of its analysis over a rate), given at the start; the others have none
///     (a caller may extrapolate the fraction).
struct static_progress {
  static_phase phase = static_phase::assembly;
  bool done = false;
  double fraction = 0;
  double seconds = 0;   ///< since the phase began
  double eta = -1;      ///< s, < 0: unknown
  int iteration = 0;    ///< solve: Newton iterations done
  double residual = 0;  ///< solve: relative residual r / force_scale, now
  double target = 0;    ///< solve: the residual it stops at (direct_static_options::tolerance)
};

/// Name of a phase, for messages ("assembly", "analysis", "factorisation", "solve").
inline const char* name_of(static_phase p) {
  switch (p) {
    case static_phase::assembly: return "assembly";
    case static_phase::analysis: return "analysis";
    case static_phase::factorisation: return "factorisation";
    case static_phase::solve: return "solve";
  }
  return "?";
}

template <class S>
struct direct_static_options {
  /// N: the residual is compared with tolerance * force_scale; 0 (the default): with
  /// tolerance * r_0, r_0 the residual of the starting state (integrate/direct_static.hpp;
  /// fix it when solving in passes, each resuming the last). Finite and >= 0.
  S force_scale = S(0);
  S tolerance = S(1e-8);   ///< relative residual at convergence
  int max_iterations = 20; ///< Newton iterations (each one force evaluation and one solve)
  double floating_stiffness = 1e-8;  ///< tie of a floating particle's dofs / mean diagonal of K
  bool throw_if_not_converged = true;
  /// With a backend that holds a factor (a second call with the same backend object):
  /// iterate on that factor instead of assembling and factorising the tangent anew (modified
  /// Newton from a tangent of an earlier, nearby state).
  bool reuse_factor = false;
  /// Called at the start and end of each phase, and while the assembly and the solve run
  /// (static_progress). Empty: not called, nothing else changes.
  std::function<void(const static_progress&)> progress;
};

struct direct_static_result {
  std::int64_t dofs = 0;         ///< free degrees of freedom
  std::int64_t matrix_nonzeros = 0;  ///< lower triangle of K_ff
  std::int64_t factor_nonzeros = 0;  ///< of the LDLT factor L
  std::int64_t floating = 0;     ///< free particles in clusters no bond links to a prescribed one
  int iterations = 0;            ///< Newton iterations taken
  double residual = 0;           ///< final relative residual r / force_scale (the scale used)
  double force_scale = 0;        ///< N: the scale used, options.force_scale or r_0; 0 if r_0 was 0
  bool converged = false;
  bool stalled = false;          ///< stopped after three iterations without progress
  bool reused = false;           ///< iterated on the backend's earlier factor (reuse_factor)
  std::string solver;            ///< the backend's name
  double assemble_seconds = 0, factor_seconds = 0, solve_seconds = 0;
};

}  // namespace beamdem
