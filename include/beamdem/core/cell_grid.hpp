// beamdem/core/cell_grid.hpp: a uniform cell grid over a set of points, for neighbour
// search in O(1) per query at bounded density (packing, contacts, halo sums).
//
// The grid covers the bounding box of the points with cubic (square) cells of edge h.
// Points are bucketed by a stable counting sort, so the visiting order of every query is
// a pure function of the positions and h: cells in lexicographic order (x fastest), and
// inside a cell increasing particle index. It does not depend on threads or allocation.
// Positions are copied in cell order, so a query reads contiguous memory.
//
// Any query radius works: a query visits the cells within ceil(radius / h) of the query
// point. The grid is fastest when h is about the largest query radius.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

// Parallel loop over independent iterations. Every loop that uses it writes only its own
// iteration's outputs, so results are identical for any thread count.
#ifndef BEAMDEM_DETAIL_OMP_FOR
#if defined(_OPENMP)
#define BEAMDEM_DETAIL_OMP_FOR _Pragma("omp parallel for schedule(static)")
#else
#define BEAMDEM_DETAIL_OMP_FOR
#endif
#endif

namespace beamdem {

template <Space Sp>
class cell_grid {
public:
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using columns = Eigen::Matrix<S, Sp::dim, Eigen::Dynamic>;
  static constexpr int D = Sp::dim;

  cell_grid() = default;
  cell_grid(const columns& x, S cell_size) { build(x, cell_size); }

  /// (Re)builds the grid over the columns of x with cells of edge `cell_size` (m). The
  /// edge is enlarged when the box would need more than 8 N + 4096 cells (sparse points
  /// in a huge box), which keeps memory O(N) and every query exact.
  void build(const columns& x, S cell_size) {
    require_positive("cell_grid cell size h", cell_size);
    const index_t n = static_cast<index_t>(x.cols());
    for (index_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) require_finite("cell_grid point coordinate", x(d, i));
    vector lo = vector::Zero(), hi = vector::Zero();
    if (n > 0) {
      lo = x.rowwise().minCoeff();
      hi = x.rowwise().maxCoeff();
    }
    h_ = cell_size;
    const double max_cells = 8.0 * double(n) + 4096.0;
    for (;;) {
      double total = 1;
      for (int d = 0; d < D; ++d) total *= std::floor(double(hi(d) - lo(d)) / double(h_)) + 1.0;
      if (total <= max_cells) break;
      h_ *= S(1.5);
    }
    inv_h_ = S(1) / h_;
    origin_ = lo;
    std::int64_t total = 1;
    for (int d = 0; d < D; ++d) {
      n_[d] = static_cast<std::int64_t>(std::floor(double(hi(d) - lo(d)) / double(h_))) + 1;
      stride_[d] = total;
      total *= n_[d];
    }
    start_.assign(static_cast<std::size_t>(total) + 1, 0);
    std::vector<std::int64_t> cell(static_cast<std::size_t>(n));
    for (index_t i = 0; i < n; ++i) {
      cell[i] = cell_of(x.col(i));
      ++start_[static_cast<std::size_t>(cell[i]) + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    sorted_.resize(static_cast<std::size_t>(n));
    xs_.resize(D, n);
    std::vector<index_t> fill(start_.begin(), start_.end() - 1);
    for (index_t i = 0; i < n; ++i) {  // increasing i: stable inside each cell
      const index_t k = fill[static_cast<std::size_t>(cell[i])]++;
      sorted_[static_cast<std::size_t>(k)] = i;
      xs_.col(k) = x.col(i);
    }
  }

  index_t size() const { return static_cast<index_t>(sorted_.size()); }
  S cell_size() const { return h_; }
  std::int64_t cell_count() const { return static_cast<std::int64_t>(start_.size()) - 1; }
  /// Point indices in cell order: the order in which a whole-grid sweep meets them.
  const std::vector<index_t>& order() const { return sorted_; }

  /// Calls f(j, r2) for every point j with |x_j - p|^2 <= radius^2, in the grid's
  /// deterministic order (see the file comment); r2 is the squared distance.
  template <class F>
  void for_each_within(const vector& p, S radius, F&& f) const {
    const S r2max = radius * radius;
    for_each_run(p, radius, [&](index_t k0, index_t k1) {
      for (index_t k = k0; k < k1; ++k) {
        const S r2 = (xs_.col(k) - p).squaredNorm();
        if (r2 <= r2max) f(sorted_[static_cast<std::size_t>(k)], r2);
      }
    });
  }

  /// Calls f(k0, k1) for every run [k0, k1) of slots (points in cell order) that a query of
  /// `radius` around p visits, in the order of for_each_within; slot k holds the point
  /// slot_point(k) at slot_position(k). For callers that filter the candidates themselves
  /// (without a branch per candidate, say).
  template <class F>
  void for_each_run(const vector& p, S radius, F&& f) const {
    if (sorted_.empty() || !(radius >= S(0))) return;
    std::array<std::int64_t, 3> a{0, 0, 0}, b{0, 0, 0};
    for (int d = 0; d < D; ++d) {
      a[d] = clamp_coord(std::floor((p(d) - radius - origin_(d)) * inv_h_));
      b[d] = clamp_coord_hi(std::floor((p(d) + radius - origin_(d)) * inv_h_), d);
      if (a[d] > b[d] || (p(d) + radius - origin_(d)) < S(0)) return;
    }
    const std::int64_t zlo = D == 3 ? a[2] : 0, zhi = D == 3 ? b[2] : 0;
    for (std::int64_t z = zlo; z <= zhi; ++z)
      for (std::int64_t y = a[1]; y <= b[1]; ++y) {
        std::int64_t row = y * stride_[1];
        if constexpr (D == 3) row += z * stride_[2];
        f(start_[static_cast<std::size_t>(row + a[0])], start_[static_cast<std::size_t>(row + b[0] + 1)]);
      }
  }
  index_t slot_point(index_t k) const { return sorted_[static_cast<std::size_t>(k)]; }
  auto slot_position(index_t k) const { return xs_.col(k); }

  /// The indices of the points within `radius` of p, in the deterministic order.
  std::vector<index_t> within(const vector& p, S radius) const {
    std::vector<index_t> out;
    for_each_within(p, radius, [&](index_t j, S) { out.push_back(j); });
    return out;
  }

private:
  std::int64_t clamp_coord(S c) const { return c < S(0) ? 0 : static_cast<std::int64_t>(std::min<S>(c, S(1e15))); }
  std::int64_t clamp_coord_hi(S c, int d) const {
    if (c < S(0)) return -1;
    return std::min<std::int64_t>(static_cast<std::int64_t>(std::min<S>(c, S(1e15))), n_[d] - 1);
  }
  std::int64_t cell_of(const vector& p) const {
    std::int64_t c = 0;
    for (int d = 0; d < D; ++d) {
      const S f = std::floor((p(d) - origin_(d)) * inv_h_);
      const std::int64_t k = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::max(f, S(0))), 0, n_[d] - 1);
      c += k * stride_[d];
    }
    return c;
  }

  vector origin_ = vector::Zero();
  S h_ = S(1), inv_h_ = S(1);
  std::array<std::int64_t, D> n_{};
  std::array<std::int64_t, D> stride_{};
  std::vector<index_t> start_;   ///< CSR over cells: points of cell c are [start_[c], start_[c+1])
  std::vector<index_t> sorted_;  ///< original index of the k-th point in cell order
  columns xs_;                 ///< positions in cell order
};

}  // namespace beamdem
