// Cell list + Verlet neighbour list with a skin, stored as a half list in CSR form (offsets + partner indices),
// with its transpose (for each particle, the entries where it is the second partner) so that forces can be
// gathered without write races and in an order that does not depend on the thread count. Each pair is stored
// once, oriented by id (the smaller id is the row), so its history never changes sign across rebuilds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/detail/omp.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::dem {

/// Periodic image shift of an entry, coded (sx+1) + 3 (sy+1) + 9 (sz+1) with s in {-1, 0, 1}: the partner sits
/// at x_j + s L. Code 13 = no shift.
inline constexpr std::uint8_t no_shift = 13;

template <class Real>
class neighbor_list {
 public:
  std::vector<std::uint32_t> offsets;    ///< N + 1: row i holds entries offsets[i] .. offsets[i+1]
  std::vector<std::uint32_t> partner;    ///< E: the second particle of each entry
  std::vector<std::uint8_t> shift;       ///< E: periodic shift code of the partner
  std::vector<std::uint32_t> t_offsets;  ///< N + 1: transpose rows
  std::vector<std::uint32_t> t_entry;    ///< E: entries where the particle is the partner, in entry order
  std::vector<std::uint32_t> t_pos;      ///< E: position of each entry in the transpose (t_entry[t_pos[e]] == e)
  std::size_t builds = 0;                ///< number of builds so far

  std::size_t entries() const noexcept { return partner.size(); }

  /// Builds the list for pairs closer than R_i + R_j + skin. Pairs of two non-free particles are skipped (they
  /// move no particle) unless `wall_pairs` (the engines compute and report their forces). Positions must already
  /// be wrapped into the periodic box.
  void build(const particles<Real>& ps, const box<Real>& b, Real skin, int threads = 1, bool parallel = false,
             bool wall_pairs = false) {
    wall_pairs_ = wall_pairs;
    (void)threads;  // used by the OpenMP clauses only
    (void)parallel;
    const std::size_t n = ps.size();
    if (n > std::numeric_limits<std::uint32_t>::max() / 2)
      throw invalid_argument("gelmech::dem::neighbor_list: too many particles for 32-bit indices");
    Real rmax = 0;
    for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, ps.radius[i]);
    const Real cut = 2 * rmax + skin;
    bin(ps, b, cut);

    offsets.assign(n + 1, 0);
    // Pass 1: count per row; pass 2: fill. Each row is independent: parallel and deterministic.
    std::vector<std::uint32_t>& cnt = count_;
    cnt.assign(n, 0);
    GELMECH_OMP(omp parallel for schedule(static) num_threads(threads) if (parallel))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      cnt[i] = static_cast<std::uint32_t>(scan_row(ps, b, skin, i, nullptr, nullptr));
    }
    for (std::size_t i = 0; i < n; ++i) offsets[i + 1] = offsets[i] + cnt[i];
    const std::size_t e = offsets[n];
    partner.resize(e);
    shift.resize(e);
    GELMECH_OMP(omp parallel for schedule(static) num_threads(threads) if (parallel))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      scan_row(ps, b, skin, i, partner.data() + offsets[i], shift.data() + offsets[i]);
    }
    // Transpose (serial counting sort over entries: entry order within each transposed row).
    t_offsets.assign(n + 1, 0);
    for (std::size_t k = 0; k < e; ++k) ++t_offsets[partner[k] + 1];
    for (std::size_t i = 0; i < n; ++i) t_offsets[i + 1] += t_offsets[i];
    t_entry.resize(e);
    t_pos.resize(e);
    cnt.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        const std::uint32_t pos = t_offsets[j] + cnt[j]++;
        t_entry[pos] = k;
        t_pos[k] = pos;
      }
    ++builds;
  }

  /// Cell index of each particle from the last build (spatial sorting uses it).
  const std::vector<std::uint32_t>& cell_of() const noexcept { return cell_of_; }

 private:
  // Cell grid over the box (periodic axes) or over the particles' extent (bounded axes).
  std::array<int, 3> nc_{};
  std::array<Real, 3> origin_{}, inv_cell_{}, len_{};
  std::array<std::vector<int>, 3> stencil_;  // unique neighbouring cell offsets per axis
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_of_, count_;
  bool wall_pairs_ = false;

  void bin(const particles<Real>& ps, const box<Real>& b, Real cut) {
    const std::size_t n = ps.size();
    for (std::size_t i = 0; i < 3 * n; ++i)
      if (!std::isfinite(ps.x[i]))
        throw runtime_error("gelmech::dem::neighbor_list: particle id " + std::to_string(ps.id[i / 3]) +
                            " has a non-finite position (the run blew up: is the time step too large?)");
    for (int d = 0; d < 3; ++d) {
      Real lo, len;
      if (b.periodic[d]) {
        lo = b.lo[d];
        len = b.length(d);
        if (len < 2 * cut) {
          throw_invalid_argument("gelmech::dem::neighbor_list", (std::string("box length along ") + "xyz"[d]).c_str(),
                                 len, ("must be >= 2 (2 R_max + skin) = " + gelmech::detail::format_value(2 * cut)).c_str());
        }
      } else {
        Real mn = std::numeric_limits<Real>::max(), mx = std::numeric_limits<Real>::lowest();
        for (std::size_t i = 0; i < n; ++i) {
          mn = std::min(mn, ps.x[3 * i + d]);
          mx = std::max(mx, ps.x[3 * i + d]);
        }
        if (n == 0) mn = mx = 0;
        lo = mn;
        len = (mx - mn) + cut;  // a little slack so the top particle lands in the last cell
      }
      int cells = static_cast<int>(std::min<Real>(std::floor(len / cut), Real(1 << 20)));
      cells = std::max(1, cells);
      nc_[d] = cells;
      origin_[d] = lo;
      len_[d] = len;
    }
    // A particle far from the others (a bounded axis with a huge extent) must not make the grid huge: coarsen
    // the largest axis until there are at most max(8 N, 4096) cells.
    const std::size_t max_cells = std::max<std::size_t>(8 * n, 4096);
    auto total = [&] { return static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2]; };
    while (total() > max_cells) {
      int d = -1;
      for (int k = 0; k < 3; ++k)
        if (nc_[k] > 1 && (d < 0 || nc_[k] > nc_[d])) d = k;
      if (d < 0) break;
      nc_[d] = (nc_[d] + 1) / 2;
    }
    for (int d = 0; d < 3; ++d) {
      const int cells = nc_[d];
      inv_cell_[d] = Real(cells) / len_[d];
      stencil_[d].clear();
      if (b.periodic[d]) {
        if (cells >= 3) stencil_[d] = {-1, 0, 1};
        else if (cells == 2) stencil_[d] = {0, 1};
        else stencil_[d] = {0};
      } else {
        stencil_[d] = (cells >= 2) ? std::vector<int>{-1, 0, 1} : std::vector<int>{0};
      }
    }
    const std::size_t ncell = static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2];
    cell_of_.resize(n);
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t c = 0;
      for (int d = 2; d >= 0; --d) {
        int k = static_cast<int>(std::floor((ps.x[3 * i + d] - origin_[d]) * inv_cell_[d]));
        k = std::min(std::max(k, 0), nc_[d] - 1);
        c = c * static_cast<std::size_t>(nc_[d]) + static_cast<std::size_t>(k);
      }
      cell_of_[i] = static_cast<std::uint32_t>(c);
      ++cell_start_[c + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_members_.resize(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_members_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Scans the neighbour cells of particle i; counts (out == nullptr) or writes the row's entries.
  std::size_t scan_row(const particles<Real>& ps, const box<Real>& b, Real skin, std::size_t i,
                       std::uint32_t* out, std::uint8_t* out_shift) const {
    std::size_t count = 0;
    const std::uint32_t c = cell_of_[i];
    const int cx = static_cast<int>(c % static_cast<std::uint32_t>(nc_[0]));
    const int cy = static_cast<int>((c / static_cast<std::uint32_t>(nc_[0])) % static_cast<std::uint32_t>(nc_[1]));
    const int cz = static_cast<int>(c / (static_cast<std::uint32_t>(nc_[0]) * static_cast<std::uint32_t>(nc_[1])));
    const int cc[3] = {cx, cy, cz};
    const std::int64_t idi = ps.id[i];
    const bool free_i = ps.mode[i] == motion::free;
    const Real* xi = &ps.x[3 * i];
    for (int oz : stencil_[2]) {
      int kz = cc[2] + oz;
      if (!wrap_cell(kz, 2, b)) continue;
      for (int oy : stencil_[1]) {
        int ky = cc[1] + oy;
        if (!wrap_cell(ky, 1, b)) continue;
        for (int ox : stencil_[0]) {
          int kx = cc[0] + ox;
          if (!wrap_cell(kx, 0, b)) continue;
          const std::size_t cell = (static_cast<std::size_t>(kz) * nc_[1] + ky) * nc_[0] + kx;
          for (std::uint32_t m = cell_start_[cell]; m < cell_start_[cell + 1]; ++m) {
            const std::uint32_t j = cell_members_[m];
            if (ps.id[j] <= idi) continue;  // half list oriented by id (also skips j == i)
            if (!free_i && !wall_pairs_ && ps.mode[j] != motion::free) continue;
            int s[3];
            Real rsq = 0;
            for (int d = 0; d < 3; ++d) {
              Real dx = xi[d] - ps.x[3 * j + d];
              s[d] = 0;
              if (b.periodic[d]) {
                const Real half = Real(0.5) * b.length(d);
                if (dx > half) s[d] = 1;
                else if (dx < -half) s[d] = -1;
                dx -= Real(s[d]) * b.length(d);
              }
              rsq += dx * dx;
            }
            const Real rc = ps.radius[i] + ps.radius[j] + skin;
            if (rsq < rc * rc) {
              if (out) {
                out[count] = j;
                out_shift[count] = static_cast<std::uint8_t>((s[0] + 1) + 3 * (s[1] + 1) + 9 * (s[2] + 1));
              }
              ++count;
            }
          }
        }
      }
    }
    return count;
  }

  bool wrap_cell(int& k, int d, const box<Real>& b) const noexcept {
    if (k >= 0 && k < nc_[d]) return true;
    if (!b.periodic[d]) return false;
    k = (k + nc_[d]) % nc_[d];
    return true;
  }
};

}  // namespace gelmech::dem
