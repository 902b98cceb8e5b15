// beamdem/scenes/presets.hpp: the diametral compression tests the main job runs
// (examples/05_diametral_compression), as presets a research code can start from, and
// `build`, which turns a preset into a packed, bonded test the way the main job does.
//
//   presets::plane_disc()        2D disc of 100,000 discs: the deflated packing (0.835 to
//                                0.82), contact half-angle floor 0.025, the direct solver,
//                                the centre read through the Michell fit over r <= 0.8 R
//   presets::tablet_3d()         3D tablet of 20,000 spheres: phi 0.64, stepping down to 0.62
//                                and 0.60 where a small tablet jams, floor 0.05, FIRE
//   presets::reference_tablet()  the tablet of the paper: 3D, mean diameter 240 um
//
// The measurements behind the 2D defaults: docs/diametral-compression.md, "The 2D defaults".
// Every preset uses strain 1e-5, equilibrium tolerance 1e-4 F and lactose (E_M 5.1 GPa,
// nu_M 0.24); the beams (E_mu, r_mu) come from the shipped calibration table of the
// packing (calibration/reference_table.hpp) unless given:
//
//   1. presets::calibrate(preset) looks up the table of the run's packing, else of the
//      same packing at the default Z and densification, else the dimension's reference
//      table, with a note for each difference; a table that cannot reach nu_M is an error
//      (unless the beams are given). With the jam fallback it also takes the beams of the
//      straight packing's table.
//   2. presets::build<Sp>(plan) packs and bonds the test. A packing that jams is packed
//      again: at the next of the preset's phi steps (3D, phi not given), or, for the
//      deflated 2D packing of a small disc (about 1,000 discs jam before 0.835), straight
//      to phi with the straight packing's beams. The report says what was done.
#pragma once

#include <beamdem/calibration/reference_table.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/packing/pack.hpp>
#include <beamdem/scenes/diametral_compression.hpp>
#include <beamdem/scenes/readings.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace beamdem::presets {

/// The material and, optionally, the beams that replace its calibration.
struct material {
  double E_M = 5.1e9;  ///< Young's modulus of the material (Pa), lactose
  double nu_M = 0.24;  ///< Poisson ratio of the material
  std::optional<double> E_mu, r_mu;  ///< given beam modulus (Pa) and radius ratio: no calibration of that one
  bool explicit_beams() const { return E_mu.has_value() || r_mu.has_value(); }
};

/// A test to build: the scene's options (E_mu, r_mu filled by calibrate), how to read it,
/// the material, and what to do when the packing jams.
struct preset {
  int dim = 2;
  diametral_compression_options options;
  reading_options reading;
  material beams;
  /// 3D with options.phi = 0 and compress_phi = 0: the fractions tried in order while the
  /// packing jams (the first is the calibrated one)
  std::vector<double> phi_steps;
  /// options.compress_phi > 0: if that packing jams, pack straight to phi instead, with the
  /// beams of the straight packing's table
  bool jam_fallback = false;
};

/// The 2D disc of discs, with a central hole of lambda R (fit_outer 0.8 without a hole;
/// with one, the fit's default annulus).
inline preset plane_disc(double lambda = 0) {
  preset p;
  p.dim = 2;
  auto& o = p.options;
  o.lambda = lambda;
  o.particles = 100000;
  o.alpha_min = 0.025;
  o.compress_phi = 0.835;
  o.solver = diametral_compression_options::solver_kind::direct;
  o.strain = 1e-5;
  o.tolerance = 1e-4;
  p.reading.fit_outer = lambda == 0 ? 0.8 : 0.0;
  p.jam_fallback = true;
  return p;
}

/// The 3D tablet of spheres, with a central hole of lambda R.
inline preset tablet_3d(double lambda = 0) {
  preset p;
  p.dim = 3;
  auto& o = p.options;
  o.lambda = lambda;
  o.particles = 20000;
  o.alpha_min = 0.05;
  o.solver = diametral_compression_options::solver_kind::fire;
  o.strain = 1e-5;
  o.tolerance = 1e-4;
  p.phi_steps = {0.64, 0.62, 0.60};
  return p;
}

/// The reference tablet of the paper (R = 2 cm, h = 1.6 cm, mean diameter 240 um, about
/// 1.4 million spheres at phi 0.64: minutes and gigabytes), from base.
inline preset reference_tablet(preset base = tablet_3d()) {
  base.options.particles = 0;
  base.options.mean_diameter = 240e-6;
  return base;
}

/// The calibration key of the packing that options o (dimension dim) ask for.
inline calibration::packing_description packing_of(int dim, const diametral_compression_options& o) {
  auto pd = calibration::packing_description::reference(dim);
  if (o.phi > 0) pd.phi = o.phi;
  if (o.Z > 0) pd.Z = o.Z;
  pd.min_bonds = o.min_bonds;
  pd.compress_phi = o.compress_phi;
  return pd;
}

/// The shipped table the beams of packing pd come from: its own, else that of the same
/// packing at the default Z and densification, else the dimension's reference table.
inline const calibration::table& calibration_table(const calibration::packing_description& pd) {
  if (const calibration::table* t = calibration::shipped_table(pd)) return *t;
  auto p = calibration::packing_description::reference(pd.dim);
  p.phi = pd.phi, p.compress_phi = pd.compress_phi;
  if (const calibration::table* t = calibration::shipped_table(p)) return *t;
  return calibration::reference_table(pd.dim);
}

/// Beams from one table.
struct beam_choice {
  double E_mu = 0, r_mu = 0;
  std::string calibration_packing;  ///< the table's packing; empty with given beams
};

/// (E_mu, r_mu) from table t, the given beams overriding; throws beamdem::error if t
/// cannot reach nu_M and the beams are not given.
inline beam_choice beams_from(const calibration::table& t, const material& m) {
  double E_cal = 0, r_cal = 0;
  try {
    const auto bp = calibration::calibrate(m.E_M, m.nu_M, t);
    E_cal = bp.E_mu, r_cal = bp.r_mu;
  } catch (const beamdem::error&) {
    if (!m.explicit_beams()) throw;
  }
  return {m.E_mu.value_or(E_cal), m.r_mu.value_or(r_cal), m.explicit_beams() ? std::string() : t.packing.str()};
}

/// A calibrated preset: what build packs, and what it falls back to.
struct plan {
  preset p;                             ///< options.E_mu, r_mu set
  calibration::packing_description packing;  ///< the run's packing
  std::string calibration_packing;      ///< the table's packing; empty with given beams
  std::optional<beam_choice> straight;  ///< the jam fallback's beams, if it applies
  std::vector<std::string> notes;       ///< where the table differs from the packing
};

namespace detail {
inline std::string note_of(const char* fmt, auto... v) {
  char s[512];
  std::snprintf(s, sizeof s, fmt, v...);
  return s;
}
}  // namespace detail

/// The notes on a table whose packing differs from the run's (the normalised stresses
/// do not depend on the beams; F and the tablet's modulus do).
inline std::vector<std::string> calibration_notes(const calibration::packing_description& run, const diametral_compression_options& o,
                                                  const calibration::packing_description& pc) {
  std::vector<std::string> n;
  if (pc.matches(run, 1e-9)) return n;
  const char* tail = "the normalised stresses do not depend on them, F and the tablet's modulus do";
  if (o.Z > 0 && std::abs(o.Z - pc.Z) > 1e-9)
    n.push_back(detail::note_of("note: --Z %g: the beams keep the calibration made at Z = %g (E_mu, r_mu); %s", o.Z, pc.Z, tail));
  if (o.min_bonds != pc.min_bonds)
    n.push_back(detail::note_of("note: --min-bonds %d: the beams keep the calibration made with %d (E_mu, r_mu); %s",
                                o.min_bonds, pc.min_bonds, tail));
  if (std::abs(run.compress_phi - pc.compress_phi) > 1e-9 || std::abs(run.phi - pc.phi) > 1e-9)
    n.push_back(detail::note_of("note: no calibration is shipped for this packing (%s); the beams keep the one of (%s); %s",
                                run.str().c_str(), pc.str().c_str(), tail));
  return n;
}

/// Step 1: the beams of the preset's packing (options.E_mu, r_mu); throws beamdem::error
/// when the table cannot reach nu_M and the beams are not given.
inline plan calibrate(const preset& p) {
  plan r{p, packing_of(p.dim, p.options), {}, {}, {}};
  const auto& t = calibration_table(r.packing);
  const auto b = beams_from(t, p.beams);
  r.p.options.E_mu = b.E_mu, r.p.options.r_mu = b.r_mu;
  r.calibration_packing = b.calibration_packing;
  if (p.jam_fallback && p.options.compress_phi > 0) {
    auto pp = r.packing;
    pp.compress_phi = 0;
    try {  // none if the straight table cannot reach nu_M: the jam is then the error
      r.straight = beams_from(calibration_table(pp), p.beams);
    } catch (const beamdem::error&) {
    }
  }
  if (!p.beams.explicit_beams()) r.notes = calibration_notes(r.packing, p.options, t.packing);
  return r;
}

/// What build did.
template <class S>
struct build_report {
  pack_report<S> pack;  ///< of the packing that held; seconds: of every attempt
  diametral_compression_options options;  ///< as built: phi, compress_phi, E_mu, r_mu
  std::string calibration_packing;        ///< the beams' table; empty with given beams
  std::vector<std::string> notes;         ///< one line per packing that jammed
  bool fell_back = false;                 ///< the deflated packing jammed: packed straight
};

namespace detail {
template <Space Sp, class Law>
std::unique_ptr<diametral_compression<Sp, Law>> build(const plan& pl, const Law* given, build_report<typename Sp::scalar>* report,
                                                      const std::function<void(const std::string&)>& note);
}  // namespace detail

/// Step 2: packs and bonds the test of plan pl on beams (throws for a bad option, or
/// pack_jammed when the last attempt jams). note, if set, receives each note as it happens.
template <Space Sp>
std::unique_ptr<diametral_compression<Sp>> build(const plan& pl, build_report<typename Sp::scalar>* report = nullptr,
                                                 const std::function<void(const std::string&)>& note = {}) {
  return detail::build<Sp, cohesive_beam<Sp>>(pl, nullptr, report, note);
}

/// The same on bonds of another law (the plan's beams are not read; the jam fallback
/// keeps these bonds).
template <Space Sp, BondLaw Law>
std::unique_ptr<diametral_compression<Sp, Law>> build(const plan& pl, const Law& bond_law,
                                                      build_report<typename Sp::scalar>* report = nullptr,
                                                      const std::function<void(const std::string&)>& note = {}) {
  return detail::build<Sp, Law>(pl, &bond_law, report, note);
}

template <Space Sp, class Law>
std::unique_ptr<diametral_compression<Sp, Law>> detail::build(const plan& pl, const Law* given,
                                                              build_report<typename Sp::scalar>* report,
                                                              const std::function<void(const std::string&)>& note) {
  using clock = std::chrono::steady_clock;
  struct attempt {
    double phi, compress_phi;
  };
  build_report<typename Sp::scalar> local;
  auto& rep = report ? *report : local;
  auto o = pl.p.options;
  rep.calibration_packing = pl.calibration_packing;
  std::vector<attempt> tries{{o.phi, o.compress_phi}};
  if (!pl.p.phi_steps.empty() && o.phi == 0 && o.compress_phi == 0) {  // with compress_phi: no steps
    tries.clear();
    for (const double phi : pl.p.phi_steps) tries.push_back({phi, 0});
  }
  if (pl.straight) tries.push_back({o.phi, 0});
  double seconds = 0;
  std::unique_ptr<diametral_compression<Sp, Law>> test;
  for (std::size_t k = 0; k < tries.size(); ++k) {
    o.phi = tries[k].phi;
    if (tries[k].compress_phi != o.compress_phi) {  // the jam fallback
      o.compress_phi = tries[k].compress_phi;
      if (!given) {
        o.E_mu = pl.straight->E_mu, o.r_mu = pl.straight->r_mu;
        rep.calibration_packing = pl.straight->calibration_packing;
      }
      rep.fell_back = true;
    }
    const auto t_try = clock::now();
    try {
      if (given)
        test = std::make_unique<diametral_compression<Sp, Law>>(o, *given, &rep.pack);
      else if constexpr (std::same_as<Law, cohesive_beam<Sp>>)
        test = std::make_unique<diametral_compression<Sp, Law>>(o, &rep.pack);
      seconds += rep.pack.seconds;
      break;
    } catch (const pack_jammed& e) {
      seconds += std::chrono::duration<double>(clock::now() - t_try).count();
      if (k + 1 == tries.size()) throw;
      std::string n;
      if (tries[k + 1].compress_phi != tries[k].compress_phi && given)
        n = detail::note_of("  note: the deflated packing (compress_phi = %.3f) jams in this disc (at %.4f); packed straight "
                            "to phi instead, with the same bonds (calibrated on the deflated packing)",
                            tries[k].compress_phi, e.phi_reached);
      else if (tries[k + 1].compress_phi != tries[k].compress_phi)
        n = detail::note_of("  note: the deflated packing (compress_phi = %.3f) jams in this disc (at %.4f); packed straight "
                            "to phi instead, with the beams of its calibration: E_mu = %g Pa, r_mu = %g",
                            tries[k].compress_phi, e.phi_reached, pl.straight->E_mu, pl.straight->r_mu);
      else
        n = detail::note_of("  phi = %.2f is not reached by this tablet (jammed at %.4f); packing again at phi = %.2f",
                            tries[k].phi, e.phi_reached, tries[k + 1].phi);
      rep.notes.push_back(n);
      if (note) note(n);
    }
  }
  rep.pack.seconds = seconds;
  rep.options = o;
  return test;
}

}  // namespace beamdem::presets
