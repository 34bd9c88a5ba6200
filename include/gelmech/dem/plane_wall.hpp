// A plane wall: an infinite flat wall normal to x, y or z, optionally moving along its normal at constant
// velocity and with a surface moving in its own plane (`shear`), in contact with every free sphere that reaches it
// through a contact law (any contact::law: the same pieces as between particles, with their tangential and rolling
// history per sphere). A force term (dem/force_terms.hpp): dem::system<Law, dem::terms<dem::plane_wall<Law>, ...>>.
//
// The wall is a body of infinite radius and mass, as LIGGGHTS' `fix wall/gran ... primitive type 1 zplane` and
// LAMMPS' `fix wall/gran ... zplane` model it: for sphere i at signed distance h = x_i - w(t) from the plane,
//   R_eff = R_i, m_eff = m_i, v_rel = v_i - u e_axis - shear, omega_j = 0, radius_j = 0,
// and the law's convention decides what is wall (contact::wall_contact): the seed's is the half-space behind the
// plane (contact while side h < R_i, r = side h, n = side e_axis); LIGGGHTS' and LAMMPS' are two-sided sheets with
// their own arithmetic for r and n (docs/engines.md 7.6). The law evaluates the contact with Law::apply_wall (the
// engines' wall levers). The position is absolute, w(t) = w0 + u t (as a prescribed particle moves: no drift).
//
// Per sphere the wall keeps the law's history (reset when the contact opens, as between particles), whether it is
// in contact, and the force the sphere exerts on the wall; wall_force() sums those in particle order (the same
// result at any thread count). Checkpoint: records() (by id) and restore(records).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "gelmech/contact/convention.hpp"
#include "gelmech/contact/type_table.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/dem/force_terms.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::dem {

template <class Law>
class plane_wall {
 public:
  using Real = typename Law::real;
  using vec3 = contact::vec3<Real>;
  static constexpr bool present = true;
  static constexpr std::size_t history_size = Law::history_size;

  struct params {
    int axis = 2;           ///< the wall's normal axis: 0 (x), 1 (y) or 2 (z)
    Real position = 0;      ///< w0: the plane's coordinate along the axis at step 0 [D]
    int side = 1;           ///< +1: the spheres are on the + side (a floor); -1: on the - side (a ceiling);
                            ///< the engines' two-sided walls (their conventions) do not use it
    Real velocity = 0;      ///< u: the plane's velocity along the axis [D/t]
    /// The wall surface's velocity in its own plane [D/t] (the engines' `shear dim v`): the plane stays where it
    /// is, the spheres feel a moving surface. Its component along the axis must be 0 (use `velocity`).
    std::array<Real, 3> shear{};
  };

  /// One sphere's contact with the wall, for a checkpoint.
  struct record {
    std::int64_t id = 0;
    std::array<Real, history_size> history{};
  };

  /// The wall with its own mixed law coefficients (its material: Law::mix(params), e.g. the particles' own), the
  /// same with spheres of every type (LAMMPS' fix wall/gran has one set of coefficients).
  plane_wall(const params& p, const typename Law::coeffs& coeffs) : p_(p), coeffs_(coeffs) { validate(); }
  /// A wall of material type `wall_type` of a type table: its contact with a sphere of type t has the coefficients
  /// materials(wall_type, t) (LIGGGHTS' `primitive type T` walls). Throws gelmech::invalid_argument for an
  /// incomplete table or a wall type outside it; a sphere's type must be a row of the table.
  plane_wall(const params& p, const contact::type_table<Law>& materials, int wall_type) : p_(p) {
    constexpr const char* where = "gelmech::dem::plane_wall";
    materials.require_complete(where);
    if (wall_type < 0 || wall_type >= materials.types())
      throw_invalid_argument(where, "wall_type", wall_type,
                             ("must lie in [0, " + std::to_string(materials.types() - 1) + "]").c_str());
    coeffs_ = materials(wall_type, 0);
    for (int t = 0; t < materials.types(); ++t) by_type_.push_back(materials(wall_type, t));
    if (by_type_.size() == 1) by_type_.clear();
    validate();
  }

 private:
  void validate() const {
    constexpr const char* where = "gelmech::dem::plane_wall";
    const params& p = p_;
    if (p.axis < 0 || p.axis > 2) throw_invalid_argument(where, "axis", p.axis, "must be 0 (x), 1 (y) or 2 (z)");
    if (p.side != 1 && p.side != -1)
      throw_invalid_argument(where, "side", p.side, "must be +1 (spheres above the plane) or -1 (below)");
    require_finite(where, "position", p.position);
    require_finite(where, "velocity", p.velocity);
    for (int d = 0; d < 3; ++d) require_finite(where, "shear", p.shear[d]);
    if (p.shear[p.axis] != 0)
      throw_invalid_argument(where, "shear", p.shear[p.axis],
                             "must lie in the wall's plane: its component along the axis moves the plane (`velocity`)");
  }

 public:
  const params& parameters() const noexcept { return p_; }
  /// The plane's coordinate at the last evaluated step.
  Real position() const noexcept { return w_; }

  // ---- the force-term interface ----

  void bind(const particles<Real>& ps) {
    const std::size_t n = ps.size();
    if (!by_type_.empty())
      for (std::size_t i = 0; i < n; ++i)
        if (ps.type[i] < 0 || std::size_t(ps.type[i]) >= by_type_.size()) {
          const std::string name = "type of particle id " + std::to_string(ps.id[i]);
          const std::string req = "must lie in [0, " + std::to_string(by_type_.size() - 1) +
                                  "]: the wall's type table has " + std::to_string(by_type_.size()) + " types";
          throw_invalid_argument("gelmech::dem::plane_wall", name.c_str(), ps.type[i], req.c_str());
        }
    history_.assign(n * (history_size > 0 ? history_size : 1), Real(0));
    active_.assign(n, 0);
    force_.assign(3 * n, Real(0));
    ids_ = ps.id;
  }
  void permute(const std::vector<std::size_t>& perm) {
    permute_rows(history_, perm, history_size > 0 ? history_size : 1);
    permute_rows(active_, perm, 1);
    permute_rows(force_, perm, 3);
    permute_rows(ids_, perm, 1);
  }
  void begin_step(Real dt, std::uint64_t step) noexcept { w_ = p_.position + p_.velocity * (Real(step) * dt); }

  /// The wall's force and torque on free sphere i. Writes only sphere i's rows (safe from several threads).
  template <bool Update>
  void add(const term_view<Real>& q, std::size_t i, Real* f, Real* t) noexcept {
    contact::pair_state<Real> s;
    if (!geometry(q.x, q.v, q.omega, q.radius, q.mass, i, q.dt, s)) {
      if (active_[i]) {
        if constexpr (Update)
          for (std::size_t h = 0; h < history_size; ++h) history_[i * history_size + h] = 0;
        active_[i] = 0;
        for (int d = 0; d < 3; ++d) force_[3 * i + d] = 0;
      }
      return;
    }
    contact::force_torque<Real> out;
    Law::template apply_wall<Update>(coeffs_of(q.type, i), s, history_.data() + i * history_size, out);
    active_[i] = 1;
    for (int d = 0; d < 3; ++d) {
      f[d] += out.force[d];
      t[d] += out.torque_i[d];
      force_[3 * i + d] = -out.force[d];
    }
  }

  /// Elastic, cohesive and spring energies of the wall's contacts (as system::energies() reports the pairs').
  Real energy(const particles<Real>& ps, const box<Real>&) const {
    Real e = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!active_[i] || ps.mode[i] != motion::free) continue;
      contact::pair_state<Real> s;
      if (!geometry(ps.x.data(), ps.v.data(), ps.omega.data(), ps.radius.data(), ps.mass.data(), i, Real(0), s))
        continue;
      const auto c = Law::energy(coeffs_of(ps.type.data(), i), s, history_.data() + i * history_size);
      e += c.normal + c.tangential + c.rolling + c.cohesion;
    }
    return e;
  }

  // ---- observers and checkpoints ----

  /// The total force of the spheres on the wall at the last evaluation [k_n D], summed in particle order.
  std::array<Real, 3> wall_force() const noexcept {
    std::array<Real, 3> s{};
    for (std::size_t i = 0; i < active_.size(); ++i)
      if (active_[i])
        for (int d = 0; d < 3; ++d) s[d] += force_[3 * i + d];
    return s;
  }
  /// Spheres in contact with the wall at the last evaluation.
  std::size_t contacts() const noexcept {
    std::size_t c = 0;
    for (auto a : active_) c += a;
    return c;
  }
  /// The history of sphere `id`'s wall contact (zeros when it does not touch the wall).
  std::array<Real, history_size> history_of(std::int64_t id) const {
    std::array<Real, history_size> h{};
    for (std::size_t i = 0; i < ids_.size(); ++i)
      if (ids_[i] == id)
        for (std::size_t k = 0; k < history_size; ++k) h[k] = history_[i * history_size + k];
    return h;
  }

  /// The open wall contacts with their histories, by sphere id (with the system's contact_records(), the state
  /// a checkpoint needs; the wall's position follows from the step).
  std::vector<record> records() const {
    std::vector<record> out;
    for (std::size_t i = 0; i < active_.size(); ++i) {
      if (!active_[i]) continue;
      record r;
      r.id = ids_[i];
      for (std::size_t k = 0; k < history_size; ++k) r.history[k] = history_[i * history_size + k];
      out.push_back(r);
    }
    return out;
  }
  /// Continues from records(): call before system::restore() (whose setup evaluation then computes the wall's
  /// forces). Throws gelmech::invalid_argument for an id that is not a particle.
  void restore(const std::vector<record>& records) {
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < ids_.size(); ++i) index.emplace(ids_[i], i);
    std::fill(history_.begin(), history_.end(), Real(0));
    std::fill(active_.begin(), active_.end(), std::uint8_t(0));
    for (const auto& r : records) {
      const auto it = index.find(r.id);
      if (it == index.end())
        throw_invalid_argument("gelmech::dem::plane_wall::restore", "record id", r.id, "is not a particle");
      active_[it->second] = 1;
      for (std::size_t k = 0; k < history_size; ++k) history_[it->second * history_size + k] = r.history[k];
    }
  }

 private:
  params p_;
  typename Law::coeffs coeffs_;
  std::vector<typename Law::coeffs> by_type_;  // per sphere type (a wall of a type table with several types)

  const typename Law::coeffs& coeffs_of(const std::int32_t* type, std::size_t i) const noexcept {
    return by_type_.empty() ? coeffs_ : by_type_[std::size_t(type[i])];
  }
  Real w_ = 0;
  std::vector<Real> history_;
  std::vector<std::uint8_t> active_;
  std::vector<Real> force_;
  std::vector<std::int64_t> ids_;

  bool geometry(const Real* x, const Real* v, const Real* w, const Real* rad, const Real* mass, std::size_t i, Real dt,
                contact::pair_state<Real>& s) const noexcept {
    using contact::wall_contact;
    constexpr wall_contact rule = Law::convention::wall;
    const int a = p_.axis;
    const Real R = rad[i];
    const Real dx = x[3 * i + a] - w_;  // the centre's signed distance from the plane
    s.n = vec3::Zero();
    if constexpr (rule == wall_contact::one_sided) {
      const Real h = Real(p_.side) * dx;
      if (!(h < R)) return false;
      s.n[a] = Real(p_.side);
      s.r = h;
      s.delta = R - h;
    } else if constexpr (rule == wall_contact::liggghts_primitive) {
      // Plane::resolveContact and FixWallGranBase::compute_force: the gap |h| - R, the overlap its negative,
      // r = R - overlap, n = h (1/r) (which may differ from +-1 in the last bit)
      const Real gap = (dx > 0 ? dx : -dx) - R;
      if (!(gap <= 0)) return false;
      s.delta = -gap;
      s.r = R - s.delta;
      s.n[a] = dx * (Real(1) / s.r);
    } else {
      // FixWallGran::post_force / granular: rsq = h^2 <= R^2, r = sqrt(rsq), n = h (1/r), delta = R - r
      const Real rsq = dx * dx;
      if (!(rsq <= R * R)) return false;
      s.r = std::sqrt(rsq);
      s.n[a] = dx * (Real(1) / s.r);
      s.delta = R - s.r;
    }
    s.rsq = s.r * s.r;
    s.radius_i = R;
    s.radius_j = 0;
    s.m_eff = mass[i];
    s.r_eff = R;
    s.v_rel = vec3(v[3 * i] - p_.shear[0], v[3 * i + 1] - p_.shear[1], v[3 * i + 2] - p_.shear[2]);
    s.v_rel[a] -= p_.velocity;
    s.omega_i = vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]);
    s.omega_j = vec3::Zero();
    s.dt = dt;
    return true;
  }
};

}  // namespace gelmech::dem
