// beamdem/solvers/petsc.hpp: PETSc's conjugate gradients preconditioned by algebraic
// multigrid as a LinearSolver backend (solvers/linear_solver.hpp): `petsc_gamg`.
//
// The optional component `petsc` of the package: `find_package(beamdem COMPONENTS petsc)`
// and link `beamdem::petsc`, which brings PETSc and MPI (Debian petsc-dev: PETSc 3.18 on
// OpenMPI, with hypre; tools/ensure-deps --solvers installs it). Only a translation unit
// that includes this header needs them: nothing else in the library refers to it.
//
// What it does:
//   - factorize(K, Z) copies K (the lower triangle, symmetric) into a PETSc AIJ matrix in
//     full storage with block size B = dofs per particle (found from Z, below), sets the
//     columns of Z (the rigid-body modes: 6 in 3D, 3 in 2D) as its near-null space
//     (MatNullSpaceCreate, MatSetNearNullSpace) and sets up the preconditioner: PCGAMG,
//     smoothed aggregation whose coarse spaces interpolate those modes exactly (or hypre's
//     BoomerAMG, petsc_options::preconditioner). The copy is counted as the analysis, the
//     preconditioner's set-up as the factorisation.
//   - solve(g) runs KSPCG from x = 0 to ||K x - g|| <= tolerance ||g|| (the unpreconditioned
//     residual: the same norm as the scene's residual checks) and throws beamdem::error,
//     with PETSc's reason, the iterations, the residual and the tolerance, when CG stops
//     otherwise (max_iterations, an indefinite matrix or preconditioner, a breakdown).
//   - report(): the name petsc_<PETSc's PC type> (petsc_gamg; petsc_hypre for BoomerAMG),
//     iterations and residual of the last solve; factor_nonzeros is the stored
//     nonzeros of every multigrid level's operator (full storage; GAMG only, 0 for
//     BoomerAMG, whose hierarchy lives in hypre), the preconditioner's memory next to K's.
// Block size: the dofs are per particle (integrate/direct_static.hpp's numbering), B =
// Z.cols() consecutive dofs each, when every free particle has all B dofs free; factorize
// checks that on Z's translation columns (nonzero on the dofs of their own component
// only) and falls back to block size 1 when it does not hold (a particle whose rotation
// alone is prescribed), which GAMG accepts with a weaker coarsening.
//
// PETSc's start and end: the first petsc_gamg initialises MPI (MPI_THREAD_FUNNELED: the
// library's OpenMP threads make no MPI call) and PETSc when the program has not, with
// PETSc's signal handlers removed and its error handler replaced by one that records the
// message factorize/solve put in the beamdem::error they throw. It never finalises them:
// a program that runs under mpirun, or wants PETSc's memory back, holds a
// petsc_environment in main(), which finalises what it initialised when it goes out of
// scope (after the solvers: a petsc_gamg destroyed after PetscFinalize frees nothing).
// PETSc reads its options database too (the command line given to petsc_environment,
// PETSC_OPTIONS, ~/.petscrc), under the prefix "beamdem_": -beamdem_ksp_monitor,
// -beamdem_pc_gamg_threshold 0.02, ... override the options here (docs/solvers.md).
// Ranks: by default the matrix lives on PETSC_COMM_SELF, one process whatever
// MPI_COMM_WORLD holds. With petsc_options::distributed it lives on PETSC_COMM_WORLD as an
// MPIAIJ matrix: every rank passes the same K, Z and g (the scene replicated on every
// rank), keeps a contiguous range of whole particles' rows (PETSc's split of the
// particles, in the dof numbering's order), solves its part, and gets the whole x back
// (VecScatterCreateToAll). Each rank then holds the replicated K and Z, its rows of the
// PETSc matrix and of the multigrid hierarchy, and the gathered x.
#pragma once

#include <beamdem/solvers/linear_solver.hpp>

#include <petscksp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace beamdem {

/// Options of petsc_gamg.
struct petsc_options {
  enum class amg { gamg, boomeramg };
  amg preconditioner = amg::gamg;  ///< PCGAMG (smoothed aggregation), or PCHYPRE's BoomerAMG
  double tolerance = 1e-10;        ///< relative residual ||K x - g|| / ||g|| of a solve
  int max_iterations = 1000;       ///< CG iterations before the solve is an error
  int block_size = 0;              ///< dofs per particle; 0: Z.cols() when the numbering allows (above)
  bool distributed = false;        ///< the solve across the ranks of PETSC_COMM_WORLD (above)
};

namespace detail::petsc {

/// The message of the last PETSc error (recorded by the error handler below).
inline std::string& last_error() {
  static std::string m;
  return m;
}
inline PetscErrorCode record_error(MPI_Comm, int line, const char* func, const char* file, PetscErrorCode n,
                                   PetscErrorType p, const char* mess, void*) {
  if (p == PETSC_ERROR_INITIAL) {
    const char* text = nullptr;
    PetscErrorMessage(n, &text, nullptr);
    last_error() = std::string(mess && *mess ? mess : (text ? text : "")) + " (" + (func ? func : "?") + ", " +
                   (file ? file : "?") + ":" + std::to_string(line) + ")";
  }
  return n;
}
/// Throws beamdem::error naming the call and PETSc's message when it failed.
inline void check(PetscErrorCode e, const char* what) {
  if (e != 0) fail("petsc_gamg: ", what, " failed (PETSc error ", int(e), "): ", last_error());
}
/// MPI and PETSc initialised (by the program, a petsc_environment or here); true when
/// this call initialised PETSc, `mpi` set when it initialised MPI too.
inline bool ensure_initialized(int* argc = nullptr, char*** argv = nullptr, bool* mpi = nullptr) {
  if (PetscFinalizeCalled) fail("petsc_gamg: PETSc was finalised already; it cannot start again in this process");
  if (PetscInitializeCalled) return false;
  int started = 0;
  MPI_Initialized(&started);
  if (!started) {
    int provided = 0;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      fail("petsc_gamg: MPI_Init_thread failed");
  }
  if (mpi) *mpi = !started;
  if (PetscInitialize(argc, argv, nullptr, nullptr) != 0) fail("petsc_gamg: PetscInitialize failed");
  PetscPopSignalHandler();  // the program's own handlers (and Catch2's) stay in charge
  PetscPushErrorHandler(record_error, nullptr);
  return true;
}

}  // namespace detail::petsc

/// PETSc (and MPI, when it is not running yet) for the lifetime of a scope, normally
/// main()'s: initialised at construction with the command line (PETSc reads its options
/// from it), finalised at destruction when this object initialised them.
class petsc_environment {
public:
  petsc_environment() { owns_ = detail::petsc::ensure_initialized(nullptr, nullptr, &mpi_); }
  petsc_environment(int& argc, char**& argv) { owns_ = detail::petsc::ensure_initialized(&argc, &argv, &mpi_); }
  petsc_environment(const petsc_environment&) = delete;
  petsc_environment& operator=(const petsc_environment&) = delete;
  ~petsc_environment() {
    if (owns_ && !PetscFinalizeCalled) PetscFinalize();
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (mpi_ && !finalized) MPI_Finalize();
  }

private:
  bool owns_ = false, mpi_ = false;
};

class petsc_gamg {
public:
  explicit petsc_gamg(petsc_options o = {}) : o_(o) {
    require_positive("petsc_gamg: tolerance", o_.tolerance);
    if (!(o_.tolerance < 1)) detail::fail("petsc_gamg: tolerance = ", o_.tolerance, " must be < 1 (a relative residual)");
    if (!(o_.max_iterations >= 1)) detail::fail("petsc_gamg: max_iterations = ", o_.max_iterations, " must be >= 1");
    if (o_.block_size < 0) detail::fail("petsc_gamg: block_size = ", o_.block_size, " must be >= 0 (0: from the near-null space)");
  }
  petsc_gamg(const petsc_gamg&) = delete;
  petsc_gamg& operator=(const petsc_gamg&) = delete;
  ~petsc_gamg() { release(); }

  void factorize(const sparse_matrix& K, const Eigen::MatrixXd& Z = {}) {
    namespace pc = detail::petsc;
    pc::ensure_initialized();
    const PetscInt n = static_cast<PetscInt>(K.rows());
    if (K.rows() != K.cols()) detail::fail("petsc_gamg: K is ", K.rows(), " x ", K.cols(), ", not square");
    if (Z.size() > 0 && Z.rows() != K.rows())
      detail::fail("petsc_gamg: the near-null space has ", Z.rows(), " rows for a ", K.rows(), "-dof matrix");
    release();
    auto t = std::chrono::steady_clock::now();
    bs_ = o_.block_size > 0 ? o_.block_size : block_size_of(Z);
    if (n % bs_ != 0) detail::fail("petsc_gamg: block_size = ", bs_, " does not divide the ", n, " dofs");
    // full symmetric storage, row by row (PETSc's AIJ is CSR); this rank's rows
    Eigen::SparseMatrix<double, Eigen::RowMajor, int> A = K.selfadjointView<Eigen::Lower>();
    A.makeCompressed();
    const MPI_Comm comm = o_.distributed ? PETSC_COMM_WORLD : PETSC_COMM_SELF;
    PetscMPIInt rank = 0, ranks = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &ranks);
    const PetscInt blocks = n / bs_, mine = blocks / ranks + (rank < blocks % ranks ? 1 : 0);
    const PetscInt first = bs_ * (rank * (blocks / ranks) + std::min<PetscInt>(rank, blocks % ranks));
    local_ = bs_ * mine;
    first_ = first;
    std::vector<PetscInt> rows(static_cast<std::size_t>(local_) + 1);
    for (PetscInt i = 0; i <= local_; ++i)
      rows[static_cast<std::size_t>(i)] = A.outerIndexPtr()[first + i] - A.outerIndexPtr()[first];
    const PetscInt* cols = A.innerIndexPtr() + A.outerIndexPtr()[first];
    const PetscScalar* vals = A.valuePtr() + A.outerIndexPtr()[first];
    pc::check(MatCreate(comm, &A_), "MatCreate");
    pc::check(MatSetSizes(A_, local_, local_, n, n), "MatSetSizes");
    pc::check(MatSetType(A_, ranks > 1 ? MATMPIAIJ : MATSEQAIJ), "MatSetType");
    pc::check(MatSetBlockSize(A_, bs_), "MatSetBlockSize");
    if (ranks > 1)
      pc::check(MatMPIAIJSetPreallocationCSR(A_, rows.data(), cols, vals), "MatMPIAIJSetPreallocationCSR (the copy of K)");
    else
      pc::check(MatSeqAIJSetPreallocationCSR(A_, rows.data(), cols, vals), "MatSeqAIJSetPreallocationCSR (the copy of K)");
    pc::check(MatSetOption(A_, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption(MAT_SYMMETRIC)");
    pc::check(MatSetOption(A_, MAT_SPD, PETSC_TRUE), "MatSetOption(MAT_SPD)");
    if (Z.cols() > 0) {
      std::vector<Vec> modes(static_cast<std::size_t>(Z.cols()));
      for (Eigen::Index k = 0; k < Z.cols(); ++k) {
        pc::check(MatCreateVecs(A_, &modes[static_cast<std::size_t>(k)], nullptr), "MatCreateVecs");
        copy_in(Z.col(k), modes[static_cast<std::size_t>(k)]);
      }
      MatNullSpace nsp = nullptr;
      pc::check(MatNullSpaceCreate(comm, PETSC_FALSE, static_cast<PetscInt>(Z.cols()), modes.data(), &nsp),
                "MatNullSpaceCreate (the rigid-body modes)");
      pc::check(MatSetNearNullSpace(A_, nsp), "MatSetNearNullSpace");
      MatNullSpaceDestroy(&nsp);
      for (auto& v : modes) VecDestroy(&v);
    }
    pc::check(MatCreateVecs(A_, &x_, &b_), "MatCreateVecs");
    pc::check(VecScatterCreateToAll(x_, &gather_, &all_), "VecScatterCreateToAll");
    r_.analyse_seconds += detail::seconds_since(t);
    t = std::chrono::steady_clock::now();
    pc::check(KSPCreate(comm, &ksp_), "KSPCreate");
    pc::check(KSPSetOperators(ksp_, A_, A_), "KSPSetOperators");
    pc::check(KSPSetType(ksp_, KSPCG), "KSPSetType(KSPCG)");
    pc::check(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    pc::check(KSPSetTolerances(ksp_, o_.tolerance, 0.0, PETSC_DEFAULT, o_.max_iterations), "KSPSetTolerances");
    PC p = nullptr;
    pc::check(KSPGetPC(ksp_, &p), "KSPGetPC");
    if (o_.preconditioner == petsc_options::amg::gamg) {
      pc::check(PCSetType(p, PCGAMG), "PCSetType(PCGAMG)");
    } else {
      pc::check(PCSetType(p, PCHYPRE), "PCSetType(PCHYPRE)");
      pc::check(PCHYPRESetType(p, "boomeramg"), "PCHYPRESetType(boomeramg)");
    }
    pc::check(KSPSetOptionsPrefix(ksp_, "beamdem_"), "KSPSetOptionsPrefix");
    pc::check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
    pc::check(KSPSetUp(ksp_), "KSPSetUp (the preconditioner's set-up)");
    r_.factor_seconds += detail::seconds_since(t);
    PCType type = nullptr;
    pc::check(PCGetType(p, &type), "PCGetType");
    r_.name = std::string("petsc_") + (type ? type : "?");  // petsc_gamg; petsc_hypre (BoomerAMG), or as PETSc's options chose
    r_.dofs = K.rows();
    r_.matrix_nonzeros = K.nonZeros();
    r_.factor_nonzeros = hierarchy_nonzeros(p);
    ++r_.refactorizations;
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& g) {
    namespace pc = detail::petsc;
    if (!ksp_) detail::fail("petsc_gamg: solve before factorize");
    if (g.size() != r_.dofs) detail::fail("petsc_gamg: a load of ", g.size(), " dofs for a ", r_.dofs, "-dof matrix");
    const auto t = std::chrono::steady_clock::now();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(g.size());
    const double gn = g.norm();
    r_.iterations = 0;
    r_.residual = 0;
    if (gn == 0) return x;
    copy_in(g, b_);
    pc::check(VecSet(x_, 0.0), "VecSet");
    pc::check(KSPSolve(ksp_, b_, x_), "KSPSolve");
    KSPConvergedReason reason;
    PetscInt its = 0;
    PetscReal rn = 0;
    pc::check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
    pc::check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
    pc::check(KSPGetResidualNorm(ksp_, &rn), "KSPGetResidualNorm");
    r_.iterations = static_cast<int>(its);
    r_.residual = double(rn) / gn;
    r_.solve_seconds += detail::seconds_since(t);
    if (reason < 0) {
      std::string why;
      if (reason == KSP_DIVERGED_PC_FAILED) {
        PC p = nullptr;
        PCFailedReason pr = PC_NOERROR;
        KSPGetPC(ksp_, &p);
        PCGetFailedReason(p, &pr);
        why = std::string(": the preconditioner failed (") + PCFailedReasons[pr] +
              "; a multigrid smoother breaks down on an indefinite or singular matrix)";
      }
      if (reason == KSP_DIVERGED_INDEFINITE_MAT || reason == KSP_DIVERGED_INDEFINITE_PC || !why.empty())
        why += ": K is likely not positive definite (a mechanism, a floating cluster left untied, a prestressed tangent)";
      detail::fail("petsc_gamg: CG on the ", r_.dofs, "-dof matrix did not converge: ", KSPConvergedReasons[reason],
                   " after ", its, " iterations, relative residual ", r_.residual, " (tolerance ", o_.tolerance,
                   ", max_iterations ", o_.max_iterations, ")", why);
    }
    pc::check(VecScatterBegin(gather_, x_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    pc::check(VecScatterEnd(gather_, x_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    const PetscScalar* a = nullptr;
    pc::check(VecGetArrayRead(all_, &a), "VecGetArrayRead");
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = double(a[i]);
    VecRestoreArrayRead(all_, &a);
    return x;
  }

  solver_report report() const { return r_; }
  int block_size() const { return bs_; }  ///< of the last factorize
  std::int64_t local_rows() const { return local_; }  ///< this rank's rows of the last factorize
  std::int64_t first_row() const { return first_; }   ///< the first of them
  const petsc_options& options() const { return o_; }

private:
  /// Z.cols() when the dofs come in blocks of Z.cols() per particle (Z's first D columns,
  /// the translations, nonzero exactly on the dofs of their own component), else 1.
  static int block_size_of(const Eigen::MatrixXd& Z) {
    const int B = static_cast<int>(Z.cols());
    const int D = B == 6 ? 3 : B == 3 ? 2 : 0;
    if (D == 0 || Z.rows() % B != 0) return 1;
    for (Eigen::Index r = 0; r < Z.rows(); ++r)
      for (int k = 0; k < D; ++k)
        if ((Z(r, k) != 0) != (r % B == k)) return 1;
    return B;
  }
  /// This rank's part of the whole vector v into x.
  template <class V>
  void copy_in(const V& v, Vec x) const {
    PetscScalar* a = nullptr;
    detail::petsc::check(VecGetArray(x, &a), "VecGetArray");
    for (PetscInt i = 0; i < local_; ++i) a[i] = v(first_ + i);
    VecRestoreArray(x, &a);
  }
  /// Stored nonzeros of the operators of every level of a PCMG hierarchy (GAMG), else 0.
  static std::int64_t hierarchy_nonzeros(PC p) {
    PetscBool is_gamg = PETSC_FALSE;
    PetscObjectTypeCompare(reinterpret_cast<PetscObject>(p), PCGAMG, &is_gamg);
    if (!is_gamg) return 0;
    PetscInt levels = 0;
    if (PCMGGetLevels(p, &levels) != 0) return 0;
    double nz = 0;
    for (PetscInt l = 0; l < levels; ++l) {
      KSP smoother = nullptr;
      Mat A = nullptr;
      MatInfo info;
      if (PCMGGetSmoother(p, l, &smoother) != 0 || KSPGetOperators(smoother, &A, nullptr) != 0 ||
          MatGetInfo(A, MAT_GLOBAL_SUM, &info) != 0)
        return 0;
      nz += info.nz_used;
    }
    return static_cast<std::int64_t>(nz);
  }
  void release() {
    if (PetscFinalizeCalled || !PetscInitializeCalled) return;  // PETSc freed everything already
    if (ksp_) KSPDestroy(&ksp_);
    if (A_) MatDestroy(&A_);
    if (x_) VecDestroy(&x_);
    if (b_) VecDestroy(&b_);
    if (gather_) VecScatterDestroy(&gather_);
    if (all_) VecDestroy(&all_);
  }

  petsc_options o_;
  Mat A_ = nullptr;
  KSP ksp_ = nullptr;
  Vec x_ = nullptr, b_ = nullptr, all_ = nullptr;
  VecScatter gather_ = nullptr;
  int bs_ = 1;
  PetscInt local_ = 0, first_ = 0;
  solver_report r_;
};
static_assert(LinearSolver<petsc_gamg>);

}  // namespace beamdem
