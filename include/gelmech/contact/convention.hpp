// Compatibility conventions: the seed paper's model, LIGGGHTS 3.8.0 and LAMMPS 29Sep2021 `pair granular`.
// A convention is a type holding the choices in which the three differ; every contact-law piece takes one as a
// template parameter. The differences are documented in docs/contact.md and tested against each engine.
#pragma once

namespace gelmech::contact {

/// Which normal force bounds the Coulomb (and rolling) cap.
enum class cap_normal_force {
  elastic,                ///< k_n delta: the repulsive elastic part only (the seed, "Coulomb on F_N^e")
  elastic_damping_abs,    ///< |k_n delta - gamma_n m_eff v_n|: the engines (cohesion F0 not included)
};

/// How the tangential (and rolling) history is carried from one step to the next.
enum class history_update {
  rotate_then_increment,   ///< rotate the stored vector into the new tangent plane keeping its length, then add
                           ///< v_t dt (LAMMPS; the seed)
  increment_then_project,  ///< add v_t dt, then project onto the new tangent plane, no rescale (LIGGGHTS)
};

/// How a sphere meets a plane wall (dem::plane_wall; docs/engines.md 7.6). With h the sphere centre's distance
/// from the plane along its normal axis (x - w):
enum class wall_contact {
  one_sided,           ///< gelmech: spheres on the wall's side only, contact while side h < R, r = side h, n = side e
  liggghts_primitive,  ///< LIGGGHTS `primitive type 1 zplane`: two-sided, contact while |h| - R <= 0,
                       ///< delta = R - |h|, r = R - delta (recomputed), n = h (1/r) e
  lammps_plane,        ///< LAMMPS `zplane lo hi`: two-sided, contact while h^2 <= R^2, r = sqrt(h^2), n = h (1/r) e
};

/// The seed paper's model (the default): caps on the elastic normal force k_n delta; objective history
/// (rotated with the contact); rolling spring k_r = k_t D^2/4, cap mu_r (D/2) k_n delta (Eq. 2-4) with
/// D -> 4 R_eff, i.e. D for equal spheres; tangential velocity and torque lever at the contact point R - delta/2.
struct seed_convention {
  static constexpr cap_normal_force cap = cap_normal_force::elastic;
  static constexpr history_update tangential_update = history_update::rotate_then_increment;
  static constexpr history_update rolling_update = history_update::rotate_then_increment;
  static constexpr bool damping_in_trial_force = true;   ///< tangential damping enters the capped force
  static constexpr bool contact_radius_velocity = true;  ///< v_t uses R - delta/2 (else full radius R)
  static constexpr int rolling_lever_per_reff = 2;       ///< epsd2 lever = 2 R_eff (= D/2 for equal spheres)
  // Engine quirks, all off: see liggghts_convention / lammps_convention.
  static constexpr bool frame_update_threshold = false;
  static constexpr bool empty_history_capped_gives_zero = false;
  static constexpr bool cap_rewrite_at_setup = false;
  static constexpr bool rolling_increment_at_setup = false;
  static constexpr bool two_sided_periodic_pairs = false;
  // Plane walls: one-sided, the pair levers (R - delta/2 for slip and torque), epsd2 sees the sphere's omega.
  static constexpr wall_contact wall = wall_contact::one_sided;
  static constexpr bool wall_torque_full_radius = false;
  static constexpr bool wall_rolling_scaled_omega = false;
  /// A contact's history is zeroed when it opens (no stale history; see liggghts_convention).
  static constexpr bool stale_history = false;
  /// Pairs of two wall particles (frozen or prescribed) are not evaluated: they move no particle.
  static constexpr bool wall_pair_forces = false;
  static constexpr const char* name = "seed";
};

/// The seed's model with LIGGGHTS' epsd2 rolling lever: k_r = k_t R_eff^2 and cap mu_r R_eff k_n delta (a quarter of
/// the seed's Eq. 3 stiffness and half its Eq. 4 cap for equal spheres). Everything else as seed_convention. This is
/// what the seed's runs used if LIGGGHTS' epsd2 was taken as is; the consolidation study compares both.
struct seed_reff_rolling_convention : seed_convention {
  static constexpr int rolling_lever_per_reff = 1;
  static constexpr const char* name = "seed-reff-rolling";
};

/// LIGGGHTS 3.8.0 `gran model hooke/stiffness tangential history rolling_friction epsd2`.
struct liggghts_convention {
  static constexpr cap_normal_force cap = cap_normal_force::elastic_damping_abs;
  static constexpr history_update tangential_update = history_update::increment_then_project;
  static constexpr history_update rolling_update = history_update::increment_then_project;
  static constexpr bool damping_in_trial_force = false;  ///< spring-only Coulomb test, no damping while sliding
  static constexpr bool contact_radius_velocity = true;
  static constexpr int rolling_lever_per_reff = 1;       ///< k_r = k_t R_eff^2, cap mu_r R_eff |F_n|
  static constexpr bool frame_update_threshold = false;
  static constexpr bool empty_history_capped_gives_zero = false;
  static constexpr bool cap_rewrite_at_setup = false;
  /// epsd2 adds one increment k_r w_t dt to the step-0 (setup) torque without storing it (docs/engines.md 4.30).
  static constexpr bool rolling_increment_at_setup = true;
  /// A pair through the periodic boundary is two ghost pairs, but LIGGGHTS negates every history value on
  /// transfer, which is right for its odd histories: one-sided evaluation is equivalent.
  static constexpr bool two_sided_periodic_pairs = false;
  /// Plane walls as `fix wall/gran ... primitive`: the pair levers, but epsd2 rolls with the surface model's wall
  /// rotation omega (R - delta/2)/r, r = R - delta (docs/engines.md 7.6).
  static constexpr wall_contact wall = wall_contact::liggghts_primitive;
  static constexpr bool wall_torque_full_radius = false;
  static constexpr bool wall_rolling_scaled_omega = true;
  /// LIGGGHTS' history rule (docs/engines.md 3.7, 4.31): an open pair's history is zeroed only while the pair is
  /// within contact_distance_factor (R_i + R_j) (dem::settings); farther apart it keeps its old (stale) history,
  /// which a re-contact resumes; a neighbour rebuild carries it only for pairs within that distance.
  static constexpr bool stale_history = true;
  /// The engines compute (and dump) the forces between wall particles too (dem::settings::wall_pairs).
  static constexpr bool wall_pair_forces = true;
  static constexpr const char* name = "liggghts";
};

/// LAMMPS 29Sep2021 `pair granular hooke ... damping mass_velocity tangential linear_history rolling sds`.
struct lammps_convention {
  static constexpr cap_normal_force cap = cap_normal_force::elastic_damping_abs;
  static constexpr history_update tangential_update = history_update::rotate_then_increment;
  static constexpr history_update rolling_update = history_update::rotate_then_increment;
  static constexpr bool damping_in_trial_force = true;
  static constexpr bool contact_radius_velocity = false;  ///< v_t uses the full radii; torque lever R - delta/2
  static constexpr int rolling_lever_per_reff = 1;
  /// History is rotated only if |h.n| k > 1e-10 F_crit (docs/engines.md 5.9, 5.13).
  static constexpr bool frame_update_threshold = true;
  /// Zero stored history with a trial force above the cap gives no force at all (5.11, 5.14).
  static constexpr bool empty_history_capped_gives_zero = true;
  /// The cap rewrite of the history happens also in the setup evaluation of step 0 (5.11).
  static constexpr bool cap_rewrite_at_setup = true;
  static constexpr bool rolling_increment_at_setup = false;
  /// A pair through the periodic boundary is evaluated from both sides with separate histories, and the
  /// rebuild that makes a direct pair periodic hands the second side the negated history, rolling included
  /// (LAMMPS' sign bug for `rolling sds`, docs/engines.md 5b). The DEM kernel reproduces this in this mode only.
  static constexpr bool two_sided_periodic_pairs = true;
  /// Plane walls as `fix wall/gran ... zplane`: the tangential torque's lever is the full radius R there (its
  /// pairs use R - delta/2; the slip velocity uses R in both), rolling as between pairs (docs/engines.md 7.6).
  static constexpr wall_contact wall = wall_contact::lammps_plane;
  static constexpr bool wall_torque_full_radius = true;
  static constexpr bool wall_rolling_scaled_omega = false;
  static constexpr bool stale_history = false;
  /// The engines compute (and dump) the forces between wall particles too (dem::settings::wall_pairs).
  static constexpr bool wall_pair_forces = true;
  static constexpr const char* name = "lammps";
};

}  // namespace gelmech::contact
