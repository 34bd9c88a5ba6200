// gelmech.analysis: the consolidation measurements on NumPy arrays of particles and curves (docs/analysis.md):
// contact numbers from positions and radii (the DEM kernel's own contact detection), their distribution, the
// correlation length by box counting, the fractal dimension, the load-bearing fraction, power laws, the modulus and
// offset yield of a loading curve, and the gelation onset. Results are dicts.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "gelmech/analysis.hpp"
#include "gelmech/contact.hpp"
#include "gelmech/dem.hpp"

#include "common.hpp"

namespace gelmech_py {

namespace an = gelmech::analysis;

inline py::dict power_law_dict(const an::power_law_result<double>& r) {
  py::dict d;
  d["quantity"] = r.quantity;
  d["exponent"] = r.exponent.value;
  d["exponent_se"] = r.exponent.std_error;
  d["prefactor"] = r.prefactor.value;
  d["prefactor_se"] = r.prefactor.std_error;
  d["exponent_ci"] = py::make_tuple(r.exponent_ci.lo, r.exponent_ci.hi);
  d["prefactor_ci"] = py::make_tuple(r.prefactor_ci.lo, r.prefactor_ci.hi);
  d["r_squared"] = r.fit.r_squared;
  d["residual_std"] = r.fit.residual_std;
  d["n"] = r.fit.n;
  d["level"] = r.level;
  d["t_factor"] = r.t_factor;
  return d;
}

inline const char* to_string(an::correlation_status s) {
  switch (s) {
    case an::correlation_status::crossed: return "crossed";
    case an::correlation_status::above_range: return "above_range";
    case an::correlation_status::below_range: return "below_range";
    case an::correlation_status::no_data: return "no_data";
  }
  return "?";
}

inline const char* to_string(an::offset_yield_status s) {
  switch (s) {
    case an::offset_yield_status::crossed: return "crossed";
    case an::offset_yield_status::not_reached: return "not_reached";
    case an::offset_yield_status::below_line: return "below_line";
  }
  return "?";
}

inline void bind_analysis(py::module_& top) {
  py::module_ m = top.def_submodule("analysis", "The consolidation measurements on arrays (docs/analysis.md)");

  m.def(
      "contact_numbers",
      [](const py::object& positions, const py::object& radii, const py::object& box_lo, const py::object& box_hi,
         std::array<bool, 3> periodic) {
        constexpr const char* where = "gelmech.analysis.contact_numbers";
        // The DEM kernel's contact detection (cell + Verlet list, overlap > 0, periodic images): a system of free
        // unit-mass spheres with a zero skin, never stepped.
        const py::object none = py::none();
        system_inputs in = make_inputs(where, positions, radii, py::float_(1.0), none, none, none, none, none, box_lo,
                                       box_hi, periodic, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.5, 0.0, {0, 0, 0}, 0, 1);
        in.settings.dt = 1e-300;  // never stepped; any dt below the critical one
        const dem::system<seed_law> sys(std::move(in.particles), in.box, in.law, in.settings);
        return to_array(sys.contact_numbers());
      },
      py::arg("positions"), py::arg("radii") = 0.5, py::arg("box_lo") = py::none(), py::arg("box_hi") = py::none(),
      py::arg("periodic") = std::array<bool, 3>{false, false, false},
      "Contacts (overlap > 0) per sphere of centres `positions` (n, 3) and `radii` (scalar or (n,)), through the "
      "periodic faces of the box (box_lo, box_hi, periodic flags) if given.");
  m.def(
      "contact_number_distribution",
      [](const py::object& z, const py::object& counted, bool include_isolated) {
        constexpr const char* where = "gelmech.analysis.contact_number_distribution";
        auto a = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(z);
        if (!a || a.ndim() != 1)
          throw_invalid_argument(where, "z", std::string(py::str(py::repr(z))).c_str(), "must be a 1-d array of integers");
        const auto h = an::contact_number_distribution<double>(std::vector<int>(a.data(), a.data() + a.size()),
                                                               to_mask(where, "counted", counted), include_isolated);
        py::dict d;
        d["counts"] = to_array(h.counts);
        d["fraction"] = to_array(h.fraction);
        d["n"] = h.n;
        d["mean"] = h.mean.value;
        d["mean_se"] = h.mean.std_error;
        d["std_dev"] = h.std_dev;
        return d;
      },
      py::arg("z"), py::arg("counted") = py::none(), py::arg("include_isolated") = true,
      "Histogram of contact numbers z over the particles with counted[i] (None: all): counts[z], fraction[z], mean "
      "(+- mean_se), std_dev.");
  m.def(
      "correlation_length",
      [](const py::object& positions, const py::object& lo, const py::object& hi, std::array<bool, 3> periodic,
         const py::object& sides, const py::object& weights, std::size_t default_count, std::size_t min_cubes,
         double threshold, bool relative_to_global) {
        constexpr const char* where = "gelmech.analysis.correlation_length";
        an::region<double> reg;
        const auto l = to_vector(where, "lo", lo), h = to_vector(where, "hi", hi);
        if (l.size() != 3) throw_invalid_argument(where, "lo.size", l.size(), "must be 3");
        if (h.size() != 3) throw_invalid_argument(where, "hi.size", h.size(), "must be 3");
        for (std::size_t k = 0; k < 3; ++k) {
          reg.lo[k] = l[k];
          reg.hi[k] = h[k];
        }
        reg.periodic = periodic;
        an::box_counting_options<double> opt;
        if (!sides.is_none()) opt.sides = to_vector(where, "sides", sides);
        opt.default_count = default_count;
        opt.min_cubes = min_cubes;
        opt.threshold = threshold;
        opt.relative_to_global = relative_to_global;
        const auto r = an::correlation_length(to_xyz(where, "positions", positions), reg, opt,
                                              weights.is_none() ? std::vector<double>{} : to_vector(where, "weights", weights));
        py::dict d;
        d["status"] = to_string(r.status);
        d["q"] = r.q.value;
        d["q_se"] = r.q.std_error;
        d["bracket"] = r.bracket;
        d["crossings"] = r.crossings;
        d["threshold"] = r.threshold;
        d["global_density"] = r.global_density;
        d["particles"] = r.particles;
        std::vector<double> side, mean, sd, ratio, rg, se;
        std::vector<std::size_t> cubes;
        for (const auto& c : r.curve) {
          side.push_back(c.side);
          cubes.push_back(c.cubes);
          mean.push_back(c.mean);
          sd.push_back(c.std_dev);
          ratio.push_back(c.ratio);
          rg.push_back(c.ratio_global);
          se.push_back(c.se_log_ratio);
        }
        py::dict curve;
        curve["side"] = to_array(side);
        curve["cubes"] = to_array(cubes);
        curve["mean"] = to_array(mean);
        curve["std_dev"] = to_array(sd);
        curve["ratio"] = to_array(ratio);
        curve["ratio_global"] = to_array(rg);
        curve["se_log_ratio"] = to_array(se);
        d["curve"] = curve;
        return d;
      },
      py::arg("positions"), py::arg("lo"), py::arg("hi"), py::arg("periodic") = std::array<bool, 3>{true, true, false},
      py::arg("sides") = py::none(), py::arg("weights") = py::none(), py::arg("default_count") = 40,
      py::arg("min_cubes") = 8, py::arg("threshold") = 0.5, py::arg("relative_to_global") = false,
      "Box counting over the centres `positions` (n, 3) in the region [lo, hi) (periodic axes wrapped): q where the "
      "ratio std/mean of the cubes' content falls through `threshold`; status 'crossed', 'above_range', "
      "'below_range' or 'no_data'; the whole curve.");
  m.def(
      "fractal_dimension",
      [](const py::object& phi, const py::object& q, double d_, double level) {
        constexpr const char* where = "gelmech.analysis.fractal_dimension";
        const auto r = an::fractal_dimension(to_vector(where, "phi", phi), to_vector(where, "q", q), d_, level);
        py::dict d;
        d["valid"] = r.valid;
        d["d_f"] = r.d_f.value;
        d["d_f_se"] = r.d_f.std_error;
        d["s"] = r.s.value;
        d["s_se"] = r.s.std_error;
        d["d_f_ci"] = py::make_tuple(r.d_f_ci.lo, r.d_f_ci.hi);
        d["d"] = r.d;
        d["law"] = power_law_dict(r.law);
        return d;
      },
      py::arg("phi"), py::arg("q"), py::arg("d") = 3.0, py::arg("level") = 0.95,
      "d_f = d - 1/s from q ~ phi^(-s), with its standard error and the interval at `level`.");
  m.def(
      "load_bearing",
      [](const py::object& rises, const py::object& endpoints, const py::object& counted, double fraction,
         const std::string& total) {
        constexpr const char* where = "gelmech.analysis.load_bearing";
        an::load_bearing_options<double> opt;
        opt.fraction = fraction;
        if (total == "positive") opt.total = an::rise_total::positive;
        else if (total == "net") opt.total = an::rise_total::net;
        else throw_invalid_argument(where, "total", total.c_str(), "must be positive or net");
        std::vector<std::pair<std::size_t, std::size_t>> ends;
        if (!endpoints.is_none()) {
          auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(endpoints);
          if (!a || a.ndim() != 2 || a.shape(1) != 2)
            throw_invalid_argument(where, "endpoints.shape", a ? shape_text(a).c_str() : "?", "must be (k, 2)");
          for (py::ssize_t k = 0; k < a.shape(0); ++k) {
            for (int c = 0; c < 2; ++c)
              if (a.at(k, c) < 0)
                throw_invalid_argument(where, ("endpoints[" + std::to_string(k) + "]").c_str(), a.at(k, c), "must be >= 0");
            ends.emplace_back(static_cast<std::size_t>(a.at(k, 0)), static_cast<std::size_t>(a.at(k, 1)));
          }
        }
        std::vector<bool> mask = to_mask(where, "counted", counted);
        if (!ends.empty() && mask.empty()) {
          std::size_t np = 0;
          for (const auto& e : ends) np = std::max({np, e.first + 1, e.second + 1});
          mask.assign(np, true);
        }
        const auto r = an::load_bearing(to_vector(where, "rises", rises), ends, mask, opt);
        py::dict d;
        d["loaded"] = r.loaded;
        d["fraction"] = r.fraction;
        d["total"] = r.total;
        d["positive"] = r.positive;
        d["negative"] = r.negative;
        d["net"] = r.net;
        d["contacts"] = r.contacts;
        d["rising"] = r.rising;
        d["unloading"] = r.unloading;
        d["unchanged"] = r.unchanged;
        d["set_size"] = r.set_size;
        d["set_size_with_ties"] = r.set_size_with_ties;
        d["contact_fraction"] = r.contact_fraction;
        d["contact_fraction_with_ties"] = r.contact_fraction_with_ties;
        d["particles_counted"] = r.particles_counted;
        d["particles_in_set"] = r.particles_in_set;
        d["particle_fraction"] = r.particle_fraction;
        d["order"] = to_array(r.order);
        d["cumulative"] = to_array(r.cumulative);
        d["in_set"] = to_array(r.in_set);
        return d;
      },
      py::arg("rises"), py::arg("endpoints") = py::none(), py::arg("counted") = py::none(), py::arg("fraction") = 0.95,
      py::arg("total") = "positive",
      "The fewest contacts carrying `fraction` of the total rise of elastic energy (rises per contact), and with "
      "endpoints (k, 2) particle rows and a `counted` mask (None: every particle named) the fraction of particles "
      "they touch.");
  m.def(
      "power_law",
      [](const py::object& x, const py::object& y, const std::string& quantity, double level) {
        constexpr const char* where = "gelmech.analysis.power_law";
        return power_law_dict(an::power_law(to_vector(where, "x", x), to_vector(where, "y", y), quantity, level));
      },
      py::arg("x"), py::arg("y"), py::arg("quantity") = "y", py::arg("level") = 0.95,
      "y = A x^b with standard errors and intervals at `level` (Student t).");
  m.def(
      "loading_curve",
      [](const py::object& strain, const py::object& stress, double offset) {
        constexpr const char* where = "gelmech.analysis.loading_curve";
        const auto r = an::loading_curve(to_vector(where, "strain", strain), to_vector(where, "stress", stress), offset);
        py::dict d;
        d["modulus"] = r.modulus.modulus.value;
        d["modulus_se"] = r.modulus.modulus.std_error;
        d["intercept"] = r.modulus.intercept.value;
        d["intercept_se"] = r.modulus.intercept.std_error;
        d["linear_points"] = r.modulus.n_points;
        d["criterion_met"] = r.modulus.criterion_met;
        d["yield_status"] = to_string(r.yield.status);
        d["yield_strain"] = r.yield.strain.value;
        d["yield_strain_se"] = r.yield.strain.std_error;
        d["yield_stress"] = r.yield.stress.value;
        d["yield_stress_se"] = r.yield.stress.std_error;
        return d;
      },
      py::arg("strain"), py::arg("stress"), py::arg("offset") = 1e-3,
      "Modulus over the longest initial linear run and the offset yield point (0.1 % by default).");
  m.def(
      "gelation_onset",
      [](const py::object& phi, const py::object& E, const py::object& E_se, double k, double floor) {
        constexpr const char* where = "gelmech.analysis.gelation_onset";
        an::gelation_onset_options<double> opt;
        opt.k = k;
        opt.floor = floor;
        const auto r = an::gelation_onset(to_vector(where, "phi", phi), to_vector(where, "E", E),
                                          to_vector(where, "E_se", E_se), opt);
        py::dict d;
        d["found"] = r.found;
        d["below_data"] = r.below_data;
        d["first_finite"] = r.first_finite;
        d["bracket"] = py::make_tuple(r.bracket.lo, r.bracket.hi);
        d["phi_g"] = r.phi_g.value;
        d["phi_g_se"] = r.phi_g.std_error;
        d["finite"] = to_array(r.finite);
        return d;
      },
      py::arg("phi"), py::arg("E"), py::arg("E_se"), py::arg("k") = 3.0, py::arg("floor") = 0.0,
      "The first phi from which every modulus is finite (E - k se > floor).");
}

}  // namespace gelmech_py
