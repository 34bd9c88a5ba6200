// gelmech.dem: a DEM system with the seed's contact law (Hooke + F0 + viscous damping + Cundall-Strack + epsd2,
// contact::seed_law<double>), without a thermostat (System) or with Langevin noise (LangevinSystem). Its positions,
// velocities, spins, forces and torques are NumPy views onto the C++ arrays (no copies; each view keeps its system
// alive). The arrays are allocated once, at construction, and never reallocated, so a view stays valid as long as it
// exists; with sort_every > 0 the rows are permuted in place at list rebuilds (read `ids` to know which is which).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gelmech/analysis/contact_energies.hpp"
#include "gelmech/contact.hpp"
#include "gelmech/dem.hpp"

#include "common.hpp"

namespace gelmech_py {

namespace dem = gelmech::dem;
using seed_law = gelmech::contact::seed_law<double>;

inline dem::motion motion_from(const char* where, const py::handle& h, std::size_t i) {
  const std::string name = "mode[" + std::to_string(i) + "]";
  if (py::isinstance<py::str>(h)) {
    const std::string s = h.cast<std::string>();
    if (s == "free") return dem::motion::free;
    if (s == "frozen") return dem::motion::frozen;
    if (s == "prescribed") return dem::motion::prescribed;
    throw_invalid_argument(where, name.c_str(), s.c_str(), "must be free, frozen or prescribed (or 0, 1, 2)");
  }
  PyObject* index = PyNumber_Index(h.ptr());  // an integer (or a NumPy integer), not a float
  if (index == nullptr) {
    PyErr_Clear();
    throw_invalid_argument(where, name.c_str(), std::string(py::str(py::repr(h))).c_str(),
                           "must be free, frozen or prescribed (or 0, 1, 2)");
  }
  const long v = py::reinterpret_steal<py::int_>(index).cast<long>();
  if (v < 0 || v > 2) throw_invalid_argument(where, name.c_str(), v, "must be free, frozen or prescribed (or 0, 1, 2)");
  return static_cast<dem::motion>(v);
}

/// Per-particle numbers: a scalar for all, or an array of n.
inline std::vector<double> per_particle(const char* where, const char* name, const py::object& obj, std::size_t n) {
  darray a = darray::ensure(obj);
  if (!a) throw_invalid_argument(where, name, std::string(py::str(py::repr(obj))).c_str(), "must be a number or an array of n numbers");
  if (a.ndim() == 0) return std::vector<double>(n, a.data()[0]);
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
    throw_invalid_argument(where, (std::string(name) + ".shape").c_str(), shape_text(a).c_str(),
                           ("must be () or (" + std::to_string(n) + ",), one per particle").c_str());
  return std::vector<double>(a.data(), a.data() + n);
}

inline std::vector<double> per_particle3(const char* where, const char* name, const py::object& obj, std::size_t n) {
  if (obj.is_none()) return std::vector<double>(3 * n, 0.0);
  std::vector<double> v = to_xyz(where, name, obj);
  if (v.size() != 3 * n)
    throw_invalid_argument(where, (std::string(name) + ".shape").c_str(), shape_text(darray::ensure(obj)).c_str(),
                           ("must be (" + std::to_string(n) + ", 3), like positions").c_str());
  return v;
}

/// Everything a system is built from, as the Python constructor receives it.
struct system_inputs {
  dem::particles<double> particles;
  dem::box<double> box;
  seed_law::params law;
  dem::settings<double> settings;
};

inline system_inputs make_inputs(const char* where, const py::object& positions, const py::object& radii,
                                 const py::object& masses, const py::object& velocities, const py::object& omegas,
                                 const py::object& ids, const py::object& mode, const py::object& group,
                                 const py::object& box_lo, const py::object& box_hi, std::array<bool, 3> periodic,
                                 double k_n, double F0, double gamma_n, double gamma_t, double k_t, double mu,
                                 double mu_r, double skin, std::array<double, 3> gravity, int sort_every, int threads) {
  system_inputs in;
  const std::vector<double> x = to_xyz(where, "positions", positions);
  const std::size_t n = x.size() / 3;
  if (n == 0) throw_invalid_argument(where, "positions.shape", "(0, 3)", "must hold at least one particle");
  const auto r = per_particle(where, "radii", radii, n), ms = per_particle(where, "masses", masses, n);
  const auto v = per_particle3(where, "velocities", velocities, n), w = per_particle3(where, "omegas", omegas, n);
  std::vector<std::int64_t> id(n);
  for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int64_t>(i);
  if (!ids.is_none()) {
    auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(ids);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
      throw_invalid_argument(where, "ids", std::string(py::str(py::repr(ids))).c_str(),
                             ("must be " + std::to_string(n) + " integers, one per particle").c_str());
    id.assign(a.data(), a.data() + n);
  }
  std::vector<dem::motion> how(n, dem::motion::free);
  if (!mode.is_none()) {
    if (py::isinstance<py::str>(mode)) {
      how.assign(n, motion_from(where, mode, 0));
    } else {
      py::list l = py::list(py::module_::import("numpy").attr("asarray")(mode, py::arg("dtype") = "object").attr("ravel")());
      if (l.size() != n)
        throw_invalid_argument(where, "mode", std::string(py::str(py::repr(mode))).c_str(),
                               ("must be one value or " + std::to_string(n) + ", one per particle").c_str());
      for (std::size_t i = 0; i < n; ++i) how[i] = motion_from(where, l[i], i);
    }
  }
  std::vector<std::int32_t> grp(n, 0);
  if (!group.is_none()) {
    const auto g = per_particle(where, "group", group, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(std::floor(g[i]) == g[i] && std::abs(g[i]) < 2147483648.0))
        throw_invalid_argument(where, ("group[" + std::to_string(i) + "]").c_str(), g[i], "must be a 32-bit integer");
      grp[i] = static_cast<std::int32_t>(g[i]);
    }
  }
  in.particles.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    in.particles.add(id[i], {x[3 * i], x[3 * i + 1], x[3 * i + 2]}, r[i], ms[i], how[i], grp[i],
                     {v[3 * i], v[3 * i + 1], v[3 * i + 2]}, {w[3 * i], w[3 * i + 1], w[3 * i + 2]});
  // The box: given, or (bounded axes only) the particles' extent with a margin of a diameter; it only documents a
  // bounded axis, the particles are binned over their actual extent.
  in.box.periodic = periodic;
  double rmax = 0;
  for (double ri : r) rmax = std::max(rmax, ri);
  for (int d = 0; d < 3; ++d) {
    double lo = x[std::size_t(d)], hi = lo;
    for (std::size_t i = 0; i < n; ++i) {
      lo = std::min(lo, x[3 * i + std::size_t(d)]);
      hi = std::max(hi, x[3 * i + std::size_t(d)]);
    }
    in.box.lo[std::size_t(d)] = lo - 2 * rmax;
    in.box.hi[std::size_t(d)] = hi + 2 * rmax;
  }
  if (!box_lo.is_none() || !box_hi.is_none()) {
    if (box_lo.is_none() || box_hi.is_none())
      throw_invalid_argument(where, box_lo.is_none() ? "box_lo" : "box_hi", "None", "must be given with the other corner");
    const auto lo = to_vector(where, "box_lo", box_lo), hi = to_vector(where, "box_hi", box_hi);
    if (lo.size() != 3) throw_invalid_argument(where, "box_lo.size", lo.size(), "must be 3");
    if (hi.size() != 3) throw_invalid_argument(where, "box_hi.size", hi.size(), "must be 3");
    for (std::size_t d = 0; d < 3; ++d) {
      in.box.lo[d] = lo[d];
      in.box.hi[d] = hi[d];
    }
  } else {
    for (int d = 0; d < 3; ++d)
      if (periodic[std::size_t(d)])
        throw_invalid_argument(where, "box_lo", "None", "must be given for a periodic box (box_lo, box_hi)");
  }
  in.law.normal = {k_n};
  in.law.cohesion = {F0};
  in.law.damping = {gamma_n, gamma_t};
  in.law.tangential = {k_t, mu};
  in.law.rolling = {mu_r};
  in.settings.skin = skin;
  in.settings.gravity = gravity;
  in.settings.sort_every = sort_every;
  in.settings.threads = threads;
  return in;
}

/// An (n, k) NumPy view onto a std::vector owned by the system `owner` (kept alive through the array's base).
template <class T>
py::array view_of(std::vector<T>& v, py::ssize_t cols, const py::object& owner, bool writable) {
  const py::ssize_t n = static_cast<py::ssize_t>(v.size()) / cols;
  py::array a = cols == 1 ? py::array_t<T>({n}, {py::ssize_t(sizeof(T))}, v.data(), owner)
                          : py::array_t<T>({n, cols}, {py::ssize_t(sizeof(T)) * cols, py::ssize_t(sizeof(T))}, v.data(), owner);
  if (!writable) a.attr("setflags")(py::arg("write") = false);
  return a;
}

template <class Sys>
void bind_system(py::class_<Sys>& c) {
  c.def("step", [](Sys& s, std::size_t n) {
        py::gil_scoped_release nogil;
        s.run(n);
      }, py::arg("n") = 1, "Advances n velocity-Verlet steps (the GIL is released meanwhile).")
      .def("rebuild", [](Sys& s) {
        s.rebuild();
        s.setup();
      }, "Rebuilds the neighbour list and recomputes the forces of the current state (after moving particles by "
         "hand: the kernel rebuilds on its own only after moves of skin/2 it made itself).")
      .def("__len__", [](const Sys& s) { return s.state().size(); })
      .def_property_readonly("x", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().x, 3, self, true); },
                             "positions (n, 3) [D]: a writable view (call rebuild() after moving particles)")
      .def_property_readonly("v", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().v, 3, self, true); },
                             "velocities (n, 3) [D/t]: a writable view")
      .def_property_readonly("omega", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().omega, 3, self, true); },
                             "angular velocities (n, 3) [1/t]: a writable view")
      .def_property_readonly("f", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().f, 3, self, false); },
                             "total forces (n, 3) of the last step [k_n D]: a read-only view")
      .def_property_readonly("torque", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().torque, 3, self, false); },
                             "total torques (n, 3) of the last step [k_n D^2]: a read-only view")
      .def_property_readonly("image", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().image, 3, self, false); },
                             "periodic image counts (n, 3): unwrapped x = x + image * box length (read-only view)")
      .def_property_readonly("radius", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().radius, 1, self, false); },
                             "radii (n,) [D] (read-only view)")
      .def_property_readonly("mass", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().mass, 1, self, false); },
                             "masses (n,) [m] (read-only view)")
      .def_property_readonly("ids", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().id, 1, self, false); },
                             "user ids (n,) (read-only view; rows follow the arrays when sort_every > 0)")
      .def_property_readonly("group", [](py::object self) { return view_of(self.cast<Sys&>().state_mut().group, 1, self, false); },
                             "group labels (n,) (read-only view)")
      .def_property_readonly("mode", [](const Sys& s) {
        py::array_t<std::uint8_t> a(static_cast<py::ssize_t>(s.state().size()));
        for (std::size_t i = 0; i < s.state().size(); ++i) a.mutable_data()[i] = static_cast<std::uint8_t>(s.state().mode[i]);
        return a;
      }, "motion per particle (a copy): 0 free, 1 frozen, 2 prescribed")
      .def_property_readonly("step_count", &Sys::step_count)
      .def_property_readonly("time", &Sys::time)
      .def_property_readonly("dt", [](const Sys& s) { return s.config().dt; })
      .def_property_readonly("rebuilds", &Sys::rebuilds)
      .def_property_readonly("lanes_in_use", &Sys::lanes_in_use)
      .def_property_readonly("box", [](const Sys& s) {
        py::dict d;
        d["lo"] = s.domain().lo;
        d["hi"] = s.domain().hi;
        d["periodic"] = s.domain().periodic;
        return d;
      })
      .def("index_of", &Sys::index_of, py::arg("id"), "Row of the particle with this id.")
      .def("time_step_limit", [](const Sys& s) {
        const auto l = s.time_step_limit();
        py::dict d;
        d["dt_critical"] = l.dt_critical;
        d["omega_max"] = l.omega_max;
        d["zeta"] = l.zeta;
        d["mode"] = l.mode;
        d["dt_recommended"] = l.dt_recommended;
        return d;
      }, "The law's critical time step for these particles (contact::critical_time_step).")
      .def("energies", [](const Sys& s) {
        const auto e = s.energies();
        py::dict d;
        d["kinetic"] = e.kinetic;
        d["rotational"] = e.rotational;
        d["normal"] = e.normal;
        d["tangential"] = e.tangential;
        d["rolling"] = e.rolling;
        d["cohesion"] = e.cohesion;
        d["gravity"] = e.gravity;
        d["elastic"] = e.elastic();
        d["total"] = e.total();
        return d;
      }, "Kinetic and rotational (free particles), spring, cohesive (-F0 delta) and gravitational energies [k_n D^2].")
      .def("contact_numbers", [](const Sys& s) { return to_array(s.contact_numbers()); }, "Contacts per particle.")
      .def("contacts", [](const Sys& s) {
        std::vector<std::int64_t> i, j;
        std::vector<double> overlap, normal, force;
        s.for_each_contact([&](std::size_t a, std::size_t b, const auto& st, const auto& fo, const double*) {
          i.push_back(static_cast<std::int64_t>(a));
          j.push_back(static_cast<std::int64_t>(b));
          overlap.push_back(st.delta);
          for (int k = 0; k < 3; ++k) {
            normal.push_back(st.n[k]);
            force.push_back(fo[k]);
          }
        });
        py::dict d;
        d["i"] = to_array(i);
        d["j"] = to_array(j);
        d["overlap"] = to_array(overlap);
        d["normal"] = to_array_n3(normal);
        d["force"] = to_array_n3(force);
        return d;
      }, "Every contact: rows i, j, overlap delta [D], unit normal from j to i, the force on i of the last step.")
      .def("contact_energies", [](const Sys& s) {
        const auto es = gelmech::analysis::contact_energies(s);
        std::vector<std::int64_t> i, j, idi, idj;
        std::vector<double> n, t, r;
        for (const auto& e : es) {
          i.push_back(static_cast<std::int64_t>(e.i));
          j.push_back(static_cast<std::int64_t>(e.j));
          idi.push_back(e.id_i);
          idj.push_back(e.id_j);
          n.push_back(e.normal);
          t.push_back(e.tangential);
          r.push_back(e.rolling);
        }
        py::dict d;
        d["i"] = to_array(i);
        d["j"] = to_array(j);
        d["id_i"] = to_array(idi);
        d["id_j"] = to_array(idj);
        d["normal"] = to_array(n);
        d["tangential"] = to_array(t);
        d["rolling"] = to_array(r);
        return d;
      }, "analysis::contact_energies: each contact's spring energies (for analysis.load_bearing).")
      .def("group_force", &Sys::group_force, py::arg("group"), "Sum of the forces on a group [k_n D].")
      .def("set_group_velocity", &Sys::set_group_velocity, py::arg("group"), py::arg("v"),
           "Sets the velocity of the group's prescribed particles (e.g. moves a wall).");
}

inline void bind_dem(py::module_& top) {
  py::module_ m = top.def_submodule("dem", "A small DEM system with the seed's contact law (docs/dem.md, docs/python.md)");
  using plain = dem::system<seed_law>;
  using brownian = dem::system<seed_law, dem::langevin<double>>;

  // The constructors share their keywords; dt = None takes the law's recommended step (a quarter of the
  // critical one) for these particles.
  auto build = [](auto tag, const system_inputs& in, std::optional<double> dt, auto&&... thermostat) {
    using S = typename decltype(tag)::type;
    dem::settings<double> st = in.settings;
    if (!dt) {
      st.dt = 1e-300;  // a probe: the critical step depends on the particles and the mixed law
      S probe(in.particles, in.box, in.law, st, thermostat...);
      st.dt = probe.time_step_limit().dt_recommended;
    } else {
      st.dt = *dt;
    }
    return std::make_unique<S>(in.particles, in.box, in.law, st, thermostat...);
  };
  struct plain_tag { using type = plain; };
  struct brownian_tag { using type = brownian; };

  const char* doc =
      "A DEM system with the seed's contact law (Hooke k_n, attraction F0, viscous damping gamma_n, gamma_t per unit "
      "effective mass, Cundall-Strack k_t, mu, epsd2 rolling mu_r) on spheres at `positions` (n, 3) with `radii` and "
      "`masses` (scalars or (n,)). mode: 'free', 'frozen', 'prescribed' (or 0, 1, 2), one or per particle. Box: "
      "box_lo, box_hi with `periodic` (x, y, z) flags; without them a bounded box around the particles. dt: None for "
      "the law's recommended step (0.25 x critical). Units: D, m, k_n (docs/dem.md).";
  py::class_<plain> sys(m, "System", doc);
  sys.def(py::init([build](const py::object& positions, const py::object& radii, const py::object& masses,
                           const py::object& velocities, const py::object& omegas, const py::object& ids,
                           const py::object& mode, const py::object& group, std::optional<double> dt,
                           const py::object& box_lo, const py::object& box_hi, std::array<bool, 3> periodic,
                           double k_n, double F0, double gamma_n, double gamma_t, double k_t, double mu, double mu_r,
                           double skin, std::array<double, 3> gravity, int sort_every, int threads) {
             const auto in = make_inputs("gelmech.dem.System", positions, radii, masses, velocities, omegas, ids, mode,
                                         group, box_lo, box_hi, periodic, k_n, F0, gamma_n, gamma_t, k_t, mu, mu_r, skin,
                                         gravity, sort_every, threads);
             return build(plain_tag{}, in, dt);
           }),
           py::arg("positions"), py::arg("radii") = 0.5, py::arg("masses") = 1.0, py::arg("velocities") = py::none(),
           py::arg("omegas") = py::none(), py::arg("ids") = py::none(), py::arg("mode") = py::none(),
           py::arg("group") = py::none(), py::kw_only(), py::arg("dt") = py::none(), py::arg("box_lo") = py::none(),
           py::arg("box_hi") = py::none(), py::arg("periodic") = std::array<bool, 3>{false, false, false},
           py::arg("k_n") = 1.0, py::arg("F0") = 0.0, py::arg("gamma_n") = 0.0, py::arg("gamma_t") = 0.0,
           py::arg("k_t") = 1.0, py::arg("mu") = 0.5, py::arg("mu_r") = 0.5, py::arg("skin") = 0.1,
           py::arg("gravity") = std::array<double, 3>{0, 0, 0}, py::arg("sort_every") = 0, py::arg("threads") = 1);
  bind_system(sys);

  py::class_<brownian> bsys(m, "LangevinSystem",
                            (std::string(doc) + " With a Langevin thermostat: temperature kT [k_n D^2], damping time "
                                                "damp [t], rotational, noise seed, noise 'uniform' or 'gaussian'.")
                                .c_str());
  bsys.def(py::init([build](const py::object& positions, const py::object& radii, const py::object& masses,
                            const py::object& velocities, const py::object& omegas, const py::object& ids,
                            const py::object& mode, const py::object& group, double kT, double damp, bool rotational,
                            std::uint64_t seed, const std::string& noise, std::optional<double> dt,
                            const py::object& box_lo, const py::object& box_hi, std::array<bool, 3> periodic,
                            double k_n, double F0, double gamma_n, double gamma_t, double k_t, double mu, double mu_r,
                            double skin, std::array<double, 3> gravity, int sort_every, int threads) {
              constexpr const char* where = "gelmech.dem.LangevinSystem";
              const auto in = make_inputs(where, positions, radii, masses, velocities, omegas, ids, mode, group, box_lo,
                                          box_hi, periodic, k_n, F0, gamma_n, gamma_t, k_t, mu, mu_r, skin, gravity,
                                          sort_every, threads);
              dem::langevin<double>::params lp{kT, damp, rotational, seed, dem::noise_kind::uniform};
              if (noise == "gaussian") lp.noise = dem::noise_kind::gaussian;
              else if (noise != "uniform") throw_invalid_argument(where, "noise", noise.c_str(), "must be uniform or gaussian");
              return build(brownian_tag{}, in, dt, dem::langevin<double>(lp));
            }),
            py::arg("positions"), py::arg("radii") = 0.5, py::arg("masses") = 1.0, py::arg("velocities") = py::none(),
            py::arg("omegas") = py::none(), py::arg("ids") = py::none(), py::arg("mode") = py::none(),
            py::arg("group") = py::none(), py::kw_only(), py::arg("kT"), py::arg("damp"), py::arg("rotational") = true,
            py::arg("seed") = std::uint64_t(4711), py::arg("noise") = "uniform", py::arg("dt") = py::none(),
            py::arg("box_lo") = py::none(), py::arg("box_hi") = py::none(),
            py::arg("periodic") = std::array<bool, 3>{false, false, false}, py::arg("k_n") = 1.0, py::arg("F0") = 0.0,
            py::arg("gamma_n") = 0.0, py::arg("gamma_t") = 0.0, py::arg("k_t") = 1.0, py::arg("mu") = 0.5,
            py::arg("mu_r") = 0.5, py::arg("skin") = 0.1, py::arg("gravity") = std::array<double, 3>{0, 0, 0},
            py::arg("sort_every") = 0, py::arg("threads") = 1)
      .def("set_kT", [](brownian& s, double kT) { s.thermostat().set_kT(kT); }, py::arg("kT"))
      .def("set_damp", [](brownian& s, double d) { s.thermostat().set_damp(d); }, py::arg("damp"))
      .def_property_readonly("kT", [](brownian& s) { return s.thermostat().parameters().kT; })
      .def_property_readonly("damp", [](brownian& s) { return s.thermostat().parameters().damp; });
  bind_system(bsys);
}

}  // namespace gelmech_py
