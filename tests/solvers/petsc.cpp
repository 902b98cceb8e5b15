// The optional PETSc backend (solvers/petsc.hpp), built where the component is found
// (tools/ensure-deps --solvers) and run in the `optional` label: CG with GAMG (and with
// BoomerAMG) on the tangent of jittered 2D and 3D beam lattices held on one face, against
// the direct solve of eigen_ldlt; the block size read from the rigid-body modes; an
// indefinite matrix, a solve out of iterations and bad options refused with the reason;
// and the direct static path on it against the Euler-Bernoulli cantilever. The case
// tagged [mpi] runs again under `mpirun -np 2` (ctest solvers_petsc_mpi): the solve split
// across the ranks gives the one-rank field to the tolerance.
#include <beamdem/solvers/petsc.hpp>  // first: the header stands alone

#include "beam_fixtures.hpp"

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/effects/external_loads.hpp>
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/scene/scene.hpp>

#include <catch2/catch.hpp>

using namespace beamdem;

namespace {

/// PETSc and MPI for the whole run, finalised at exit (mpirun wants MPI_Finalize).
void start_petsc() { static petsc_environment petsc; }

/// The rest tangent of an m^D jittered lattice of beams held on its face x = 0 (its
/// particles prescribed), its rigid-body modes, and a load.
template <int D>
struct held_lattice {
  sparse_matrix K;
  Eigen::MatrixXd Z;
  Eigen::VectorXd g;
  explicit held_lattice(int m) {
    using Sp = space<D, double>;
    using law = cohesive_beam<Sp>;
    const double h = 1e-3;
    test::lattice_cluster<Sp> c(m, m, m, h, 1500, 11);
    scene<Sp, bond_forces<law>> s{std::move(c.p), bond_forces<law>(law(2e9, 0.5, 0.3))};
    for (beamdem::index_t i = 0; i < s.p.size(); ++i)
      if (s.p.x(0, i) < 0.5 * h) s.p.prescribe(i);
    s.template get<bond_forces<law>>().connect(s.p, c.pairs);
    s.prepare();
    std::int64_t nf = 0;
    const auto dof = free_dofs(s.p, nf);
    K = bond_tangent(s.p, s.template get<bond_forces<law>>().b, dof, nf);
    Z = rigid_body_modes(s.p, dof, nf);
    g = Eigen::VectorXd::LinSpaced(nf, -1, 2);
  }
};

double relative_residual(const sparse_matrix& K, const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  return (K.selfadjointView<Eigen::Lower>() * x - g).norm() / g.norm();
}

sparse_matrix laplacian(int m) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const int k = i * m + j;
      t.emplace_back(k, k, 4);
      if (i + 1 < m) t.emplace_back(k + m, k, -1);
      if (j + 1 < m) t.emplace_back(k + 1, k, -1);
    }
  sparse_matrix K(m * m, m * m);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("petsc_gamg solves a lattice's tangent as eigen_ldlt does, to its tolerance", "[solvers][petsc]",
                       ((int D), D), 2, 3) {
  start_petsc();
  const held_lattice<D> L(D == 2 ? 24 : 9);
  eigen_ldlt e;
  e.factorize(L.K);
  const Eigen::VectorXd xe = e.solve(L.g);
  for (const auto amg : {petsc_options::amg::gamg, petsc_options::amg::boomeramg}) {
    petsc_options o;
    o.preconditioner = amg;
    petsc_gamg p(o);
    p.factorize(L.K, L.Z);
    CHECK(p.block_size() == D + (D == 2 ? 1 : 3));  // the modes' numbering: a particle's dofs together
    const Eigen::VectorXd x = p.solve(L.g);
    const solver_report r = p.report();
    INFO(r.name << ": " << L.K.rows() << " dofs, " << r.iterations << " iterations, residual " << r.residual
                << ", true residual " << relative_residual(L.K, x, L.g) << ", error "
                << (x - xe).norm() / xe.norm());
    // CG's recursive residual is the true one to round-off at this size
    CHECK(relative_residual(L.K, x, L.g) <= 1.01 * o.tolerance);
    CHECK(r.residual <= o.tolerance);
    // error <= cond(K) * residual: 1e-6 allows a condition number up to 1e4 (8e-15 measured)
    CHECK((x - xe).norm() <= 1e-6 * xe.norm());
    CHECK(r.iterations > 0);
    CHECK(r.iterations < 200);  // multigrid: plain CG is at 1e-2 after 1000 iterations here
    CHECK(r.dofs == L.K.rows());
    if (amg == petsc_options::amg::gamg) {
      CHECK(r.name == "petsc_gamg");
      CHECK(r.factor_nonzeros >= 2 * L.K.nonZeros() - L.K.rows());  // the finest level is K itself
    } else {
      CHECK(r.name == "petsc_hypre");
    }
    p.factorize(L.K, L.Z);  // again: the old matrix and preconditioner are released
    CHECK(relative_residual(L.K, p.solve(L.g), L.g) <= 1.01 * o.tolerance);
    CHECK(p.report().refactorizations == 2);
  }
}

TEST_CASE("petsc_gamg distributed: the field split across the ranks is the one-rank field", "[solvers][petsc][mpi]") {
  start_petsc();
  const held_lattice<3> L(8);
  int ranks = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
  petsc_gamg one;  // PETSC_COMM_SELF: the whole matrix on this rank
  one.factorize(L.K, L.Z);
  const Eigen::VectorXd x1 = one.solve(L.g);
  petsc_options o;
  o.distributed = true;
  petsc_gamg split(o);
  split.factorize(L.K, L.Z);
  const Eigen::VectorXd x = split.solve(L.g);
  INFO(ranks << " ranks, " << split.local_rows() << " of " << L.K.rows() << " rows here from " << split.first_row()
             << ", " << split.report().iterations << " iterations (one rank: " << one.report().iterations << ")");
  CHECK(split.local_rows() % 6 == 0);  // whole particles
  if (ranks > 1) CHECK(split.local_rows() < L.K.rows());
  long long total = split.local_rows();
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_LONG_LONG, MPI_SUM, PETSC_COMM_WORLD);
  CHECK(total == L.K.rows());
  CHECK(relative_residual(L.K, x, L.g) <= 1.01 * o.tolerance);
  // two CG solves to 1e-10 of the same system: the same field to cond(K) * 1e-10
  CHECK((x - x1).norm() <= 1e-6 * x1.norm());
}

TEST_CASE("petsc_gamg without a near-null space: block size 1", "[solvers][petsc]") {
  const sparse_matrix K = laplacian(50);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(K.rows());
  petsc_gamg p;
  p.factorize(K, Eigen::MatrixXd());
  CHECK(p.block_size() == 1);
  CHECK(relative_residual(K, p.solve(g), g) <= 1.01e-10);
  CHECK(p.solve(Eigen::VectorXd::Zero(K.rows())).norm() == 0);  // a zero load: x = 0, no iteration
  CHECK(p.report().iterations == 0);
}

TEST_CASE("petsc_gamg names the reason, the iterations and the tolerance when CG fails", "[solvers][petsc]") {
  SECTION("an indefinite matrix") {
    sparse_matrix K = laplacian(20);
    for (int k = 0; k < 40; ++k) K.coeffRef(k, k) = -4;  // a negative block: indefinite
    petsc_gamg p;
    p.factorize(K, Eigen::MatrixXd());
    CHECK_THROWS_WITH(p.solve(Eigen::VectorXd::LinSpaced(K.rows(), 1, 2)),
                      Catch::Contains("400-dof") && Catch::Contains("did not converge") && Catch::Contains("not positive definite") &&
                          Catch::Contains("iterations") && Catch::Contains("tolerance 1e-10"));
  }
  SECTION("out of iterations") {
    const held_lattice<3> L(6);
    petsc_options o;
    o.max_iterations = 2;
    petsc_gamg p(o);
    p.factorize(L.K, L.Z);
    CHECK_THROWS_WITH(p.solve(L.g), Catch::Contains("DIVERGED_ITS") && Catch::Contains("after 2 iterations") &&
                                        Catch::Contains("max_iterations 2"));
  }
  SECTION("bad options and calls") {
    CHECK_THROWS_WITH(petsc_gamg(petsc_options{.tolerance = 0}), Catch::Contains("tolerance = 0"));
    CHECK_THROWS_WITH(petsc_gamg(petsc_options{.tolerance = -1e-8}), Catch::Contains("tolerance = -1e-08"));
    CHECK_THROWS_WITH(petsc_gamg(petsc_options{.tolerance = 1}), Catch::Contains("tolerance = 1 must be < 1"));
    CHECK_THROWS_WITH(petsc_gamg(petsc_options{.max_iterations = 0}), Catch::Contains("max_iterations = 0 must be >= 1"));
    CHECK_THROWS_WITH(petsc_gamg(petsc_options{.block_size = -2}), Catch::Contains("block_size = -2"));
    petsc_gamg p(petsc_options{.block_size = 7});
    CHECK_THROWS_WITH(p.factorize(laplacian(10), Eigen::MatrixXd()), Catch::Contains("block_size = 7 does not divide the 100"));
    petsc_gamg q;
    CHECK_THROWS_WITH(q.solve(Eigen::VectorXd::Ones(3)), Catch::Contains("solve before factorize"));
  }
}

TEST_CASE("direct_static on petsc_gamg: a chain cantilever deflects P L^3 / (3 E I)", "[solvers][petsc]") {
  test::chain<3> c;  // tests/beam_fixtures.hpp
  const double P = c.tip_load();
  c.load_tip(P, 1);
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;
  petsc_gamg p;
  const auto r = direct_static(c.s, c.b(), o, p);
  CHECK(r.converged);
  CHECK(r.solver == "petsc_gamg");
  CHECK(c.s.p.x(1, c.n - 1) == Approx(c.deflection(P)).epsilon(1e-3));
}
