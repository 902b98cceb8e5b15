// beamdem/beamdem.hpp: umbrella header of the core: particles, bonds, the bond laws,
// the effects, the scene and the integrators. Packing (packing/), stress estimators
// (stress/), closed forms (analytic/), calibration (calibration/), ready-made tests
// (scenes/), I/O (io/) and the solver backends (solvers/) are included by their own
// headers, each of which compiles alone.
#pragma once

#include <beamdem/version.hpp>  // first: its #error names C++20 before any C++20 code fails

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/effects/damping.hpp>
#include <beamdem/effects/contacts.hpp>
#include <beamdem/effects/driven_groups.hpp>
#include <beamdem/effects/effect.hpp>
#include <beamdem/effects/external_loads.hpp>
#include <beamdem/effects/gravity.hpp>
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/integrate/relax.hpp>
#include <beamdem/integrate/velocity_verlet.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/laws/cohesive_beam.hpp>
#include <beamdem/laws/contact.hpp>
#include <beamdem/laws/parallel_bond.hpp>
#include <beamdem/scene/scene.hpp>
