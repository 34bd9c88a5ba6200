// gelmech-theory: the seed paper's micromechanical theory on its Table I parameters (reduced units D = k_n = 1,
// stresses in k_n/D). Prints the critical strains (Eq. 15-16), the sliding band over a strain range (Eq. 13-14),
// sigma_33(e_o) of the chain network at one volume fraction (Eq. 17-20, closed form and quadrature) and the yield
// stress P_Y(phi) with its exponent (Eq. 21), as tables or CSV (--csv, or --out DIR: one file per table,
// written to a temporary name and renamed, so a reader never sees half a file).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../common/program.hpp"
#include "gelmech/core/version.hpp"
#include "gelmech/theory.hpp"

namespace th = gelmech::theory;

namespace {

struct options {
  std::vector<double> F0{0.005, 0.025};  // F0/(k_n D), Table I: 0.005 and 0.025
  double kt_kn = 1, mu = 0.5, mu_r = 0.5, kr_ratio = 1;
  int m = 2;
  double d = 3, d_f = 2.3, d_1 = 1.6, c_q = 1, c_N = 1, c_kn = 1, c_kt = 1, z = 4;
  double alpha_prefactor = 3.3, alpha_exponent = 4.0 / 3.0;
  std::string level = "particle", band = "exact", slip = "coulomb", sigma_criterion = "chain";
  double strain_max = 5;  // in units of e_c
  int strain_points = 11;
  double phi = 0.2;  // for sigma_33(e_o)
  double phi_min = 0.08, phi_max = 0.4;
  int phi_points = 9;
  double tolerance = 1e-10;  // quadrature check of sigma_33
  bool csv = false;
  std::string out;
};

/// "gelmech-theory: --mu = -0.5 must be finite and >= 0" on stderr, exit code 1 (bad input).
[[noreturn]] void bad(const std::string& option, double value, const std::string& requirement) {
  std::cerr << "gelmech-theory: " << option << " = " << gelmech::detail::format_value(value) << " " << requirement
            << "\n";
  std::exit(gelmech_programs::exit_error);
}
void positive(const char* option, double v) {
  if (!(v > 0) || !std::isfinite(v)) bad(option, v, "must be finite and > 0");
}
void nonnegative(const char* option, double v) {
  if (!(v >= 0) || !std::isfinite(v)) bad(option, v, "must be finite and >= 0");
}

void check(const options& o) {
  if (o.F0.empty()) bad("--F0", 0, "needs at least one value");
  for (double f : o.F0) nonnegative("--F0", f);
  positive("--kt-kn", o.kt_kn);
  nonnegative("--mu", o.mu);
  nonnegative("--mu-r", o.mu_r);
  positive("--kr-ratio", o.kr_ratio);
  if (o.m != 1 && o.m != 2) bad("--m", o.m, "must be 1 (sliding only) or 2 (rolling and sliding)");
  positive("--d", o.d);
  positive("--df", o.d_f);
  if (!(o.d_f < o.d)) bad("--df", o.d_f, "must be < --d = " + gelmech::detail::format_value(o.d));
  positive("--d1", o.d_1);
  positive("--c-q", o.c_q);
  positive("--c-N", o.c_N);
  positive("--c-kn", o.c_kn);
  positive("--c-kt", o.c_kt);
  positive("--z", o.z);
  positive("--alpha-prefactor", o.alpha_prefactor);
  if (!std::isfinite(o.alpha_exponent)) bad("--alpha-exponent", o.alpha_exponent, "must be finite");
  positive("--strain-max", o.strain_max);
  if (o.strain_points < 2) bad("--strain-points", o.strain_points, "must be >= 2");
  if (!(o.phi > 0 && o.phi < 1)) bad("--phi", o.phi, "must lie in (0, 1)");
  if (!(o.phi_min > 0 && o.phi_min < 1)) bad("--phi-min", o.phi_min, "must lie in (0, 1)");
  if (!(o.phi_max > 0 && o.phi_max < 1)) bad("--phi-max", o.phi_max, "must lie in (0, 1)");
  if (!(o.phi_max >= o.phi_min)) bad("--phi-max", o.phi_max, "must be >= --phi-min");
  if (o.phi_points < 1) bad("--phi-points", o.phi_points, "must be >= 1");
  if (!(o.tolerance > 0 && o.tolerance < 1)) bad("--tolerance", o.tolerance, "must lie in (0, 1)");
}

th::yield_params<double> yield_params_of(const options& o, double F0) {
  th::yield_params<double> y;
  y.D = 1;
  y.k_n = 1;
  y.k_t = o.kt_kn;
  y.mu = o.mu;
  y.F0 = F0;
  y.rolling = {o.mu_r, o.kr_ratio};
  y.m = o.m;
  y.chain = {o.d, o.d_f, o.d_1, o.c_q, o.c_N, o.c_kn, o.c_kt};
  y.alpha_prefactor = o.alpha_prefactor;
  y.alpha_exponent = o.alpha_exponent;
  y.z = o.z;
  y.level = o.level == "particle"          ? th::yield_strain_level::particle
            : o.level == "chain_stiffness" ? th::yield_strain_level::chain_stiffness
                                           : th::yield_strain_level::chain;
  return y;
}

struct table {
  std::string name;   // file name stem
  std::string title;  // one line printed above the readable table
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Cells are kept with 10 significant digits (CSV); the readable table shows them as they are, right-aligned.
void print_readable(const table& t, std::ostream& os) {
  os << "\n" << t.title << "\n";
  std::vector<std::size_t> w(t.header.size());
  for (std::size_t j = 0; j < w.size(); ++j) {
    w[j] = t.header[j].size();
    for (const auto& r : t.rows) w[j] = std::max(w[j], r[j].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t j = 0; j < cells.size(); ++j) {
      os << (j ? "  " : "  ") << std::string(w[j] - cells[j].size(), ' ') << cells[j];
    }
    os << "\n";
  };
  line(t.header);
  for (const auto& r : t.rows) line(r);
}

void print_csv(const table& t, std::ostream& os) {
  for (std::size_t j = 0; j < t.header.size(); ++j) os << (j ? "," : "") << t.header[j];
  os << "\n";
  for (const auto& r : t.rows) {
    for (std::size_t j = 0; j < r.size(); ++j) os << (j ? "," : "") << r[j];
    os << "\n";
  }
}

/// Writes DIR/<name>.csv via a temporary file in the same directory and a rename (atomic on POSIX).
void write_csv_atomically(const table& t, const std::filesystem::path& dir) {
  const std::filesystem::path target = dir / (t.name + ".csv");
  const std::filesystem::path tmp = dir / ("." + t.name + ".csv.tmp");
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) throw gelmech::runtime_error("gelmech-theory: cannot write " + tmp.string());
    print_csv(t, f);
    f.flush();
    if (!f) throw gelmech::runtime_error("gelmech-theory: error writing " + tmp.string());
  }
  std::filesystem::rename(tmp, target);
  std::cout << "wrote " << target.string() << "\n";
}

std::vector<table> compute(const options& o) {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  table crit{"critical_strain", "Critical strains (particle level, Eq. 15-16; yield strain at level '" + o.level + "')",
             {"F0/(knD)", "e_c", "e_c_rolling", "e_y(phi=" + num(o.phi, 4) + ")", "yields_by"}, {}};
  table band{"sliding_band", "Sliding band at particle level (Eq. 13-14, " + o.band +
                                 " model): contacts with theta_lo < theta < theta_hi slide",
             {"F0/(knD)", "e_o", "e_o/e_c", "sliding", "theta_lo[deg]", "theta_hi[deg]", "width[deg]", "fraction"}, {}};
  table sig{"sigma33", "", {"F0/(knD)", "e_o", "e_o/e_y", "sliding", "sigma33", "sigma33_quad", "rel_diff", "sigma33_elastic"}, {}};
  table ys{"yield_stress", "Yield stress P_Y(phi) (Eq. 21; stress in k_n/D) and its exponent dlnP_Y/dlnphi",
           {"F0/(knD)", "phi", "alpha", "q/D", "e_y", "P_Y", "dlnP/dlnphi", "yields_by"}, {}};
  const th::band_model bm = o.band == "exact" ? th::band_model::exact : th::band_model::paper_single_angle;
  const th::gauss_kronrod_integrator<double, 21> gk{o.tolerance, 400};
  for (double F0 : o.F0) {
    const th::yield_params<double> y = yield_params_of(o, F0);
    const th::contact_params<double> c = th::particle_contact(1.0, o.kt_kn, o.mu, F0, 1.0);
    const th::yield_onset<double> on = th::network_yield_strain(c, y.rolling, o.m);
    const th::yield_onset<double> on_phi = th::yield_strain(y, o.phi);
    crit.rows.push_back({num(F0, 10), num(on.sliding_strain, 10), o.m == 2 ? num(on.rolling_strain, 10) : "-",
                         num(on_phi.strain, 10), on_phi.by_rolling ? "rolling" : "sliding"});

    const double ec = on.sliding_strain;  // the band table is at particle level
    for (int i = 0; i < o.strain_points; ++i) {
      const double f = o.strain_max * i / (o.strain_points - 1);
      const double e_o = (ec > 0 ? ec : 1e-2) * f;
      const th::sliding_band<double> b = th::sliding_band_at(c, e_o, bm);
      const bool s = b.sliding;
      // fraction of the (isotropic) contacts that slide: int_band sin = cos(theta_lo) - cos(theta_hi)
      const double fraction = s ? b.edge_lo.cos - b.edge_hi.cos : 0.0;
      band.rows.push_back({num(F0, 10), num(e_o, 10), num(f, 10), s ? "yes" : "no", s ? num(b.theta_lo * deg, 10) : "-",
                           s ? num(b.theta_hi * deg, 10) : "-", s ? num(b.width * deg, 10) : "-", num(fraction, 10)});
    }

    // sigma_33 at phi on the strain range of the band table, in units of the network's yield strain e_y
    th::stress_params<double> p =
        o.sigma_criterion == "chain" ? th::chain_stress_params(y, o.phi) : th::seed_stress_params(y, o.phi);
    p.band = bm;
    p.slip = o.slip == "coulomb" ? th::slip_law::coulomb : th::slip_law::seed_eq19;
    const double e_y = on_phi.strain, e_first = th::onset_strain(p);
    sig.title = "sigma_33(e_o) of the chain network at phi = " + num(o.phi, 6) + " (Eq. 17-20, chain forces; " +
                (o.sigma_criterion == "chain" ? "the chains' own contacts first slide at e_o = "
                                              : "sliding decided at the yield level, from e_o = ") +
                num(e_first, 6) + "; stress in k_n/D; quadrature: Boost Gauss-Kronrod, tol " + num(o.tolerance, 2) + ")";
    for (int i = 0; i < o.strain_points; ++i) {
      const double f = o.strain_max * i / (o.strain_points - 1);
      const double e_o = (e_y > 0 ? e_y : 1e-2) * f;
      const th::stress_terms<double> t = th::sigma33_terms(p, e_o);
      const th::quadrature_result<double> q = th::sigma33_quadrature(p, e_o, gk);
      const double rel = t.total > 0 ? std::abs(q.value - t.total) / t.total : std::abs(q.value);
      sig.rows.push_back({num(F0, 10), num(e_o, 10), num(f, 10), t.sliding ? "yes" : "no", num(t.total, 10),
                          num(q.value, 10), num(rel, 3), num(th::sigma33_elastic(p, e_o), 10)});
    }

    for (int i = 0; i < o.phi_points; ++i) {
      const double phi = o.phi_points == 1 ? o.phi_min : o.phi_min + (o.phi_max - o.phi_min) * i / (o.phi_points - 1);
      const th::yield_point<double> yp = th::yield_at(y, phi);
      ys.rows.push_back({num(F0, 10), num(phi, 10), num(th::load_bearing_fraction(y, phi), 10),
                         num(th::chain_length(y.chain, phi, 1.0), 10), num(yp.strain, 10), num(yp.stress, 10),
                         num(yp.exponent, 10), yp.by_rolling ? "rolling" : "sliding"});
    }
  }
  return {crit, band, sig, ys};
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  CLI::App app{"gelmech-theory: critical strain, sliding band, sigma_33 and yield stress of the seed's theory "
               "(reduced units D = k_n = 1; defaults: Table I, d = 3, d_f = 2.3, d_1 = 1.6, z = 4, "
               "alpha = 3.3 phi^(4/3), m = 2)"};
  app.add_option("--F0", o.F0, "F0/(k_n D), one value or a comma-separated list (Table I: 0.005,0.025)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--kt-kn", o.kt_kn, "k_t/k_n")->capture_default_str();
  app.add_option("--mu", o.mu, "sliding friction mu")->capture_default_str();
  app.add_option("--mu-r", o.mu_r, "rolling friction mu_r")->capture_default_str();
  app.add_option("--kr-ratio", o.kr_ratio, "k_r/(k_t L^2); Eq. (3): 1")->capture_default_str();
  app.add_option("--m", o.m, "1 sliding only, 2 rolling and sliding (Eq. 19)")->capture_default_str();
  app.add_option("--d", o.d, "Euclidean dimension")->capture_default_str();
  app.add_option("--df", o.d_f, "fractal dimension d_f < d")->capture_default_str();
  app.add_option("--d1", o.d_1, "chain dimension d_1 (1 straight ... 1.6 self-avoiding)")->capture_default_str();
  app.add_option("--c-q", o.c_q, "prefactor of q/D = c_q phi^(-1/(d-d_f))")->capture_default_str();
  app.add_option("--c-N", o.c_N, "prefactor of N_c = c_N (q/D)^d_1")->capture_default_str();
  app.add_option("--c-kn", o.c_kn, "prefactor of k_n,c = c_kn k_n phi^(d_1/(d-d_f))")->capture_default_str();
  app.add_option("--c-kt", o.c_kt, "prefactor of k_t,c = c_kt k_t phi^((2+d_1)/(d-d_f))")->capture_default_str();
  app.add_option("--z", o.z, "chain coordination number (constant)")->capture_default_str();
  app.add_option("--alpha-prefactor", o.alpha_prefactor, "alpha = prefactor phi^exponent")->capture_default_str();
  app.add_option("--alpha-exponent", o.alpha_exponent, "exponent of alpha(phi)")->capture_default_str();
  app.add_option("--level", o.level, "contacts whose Eq. (15) sets the yield strain")
      ->check(CLI::IsMember({"particle", "chain_stiffness", "chain"}))
      ->capture_default_str();
  app.add_option("--band", o.band, "sliding band: exact (both roots) or paper (theta > theta_r)")
      ->check(CLI::IsMember({"exact", "paper"}))
      ->capture_default_str();
  app.add_option("--slip", o.slip, "force on the band: coulomb mu(P+F0), or seed_eq19 (mu P as printed)")
      ->check(CLI::IsMember({"coulomb", "seed_eq19"}))
      ->capture_default_str();
  app.add_option("--sigma-criterion", o.sigma_criterion,
                 "who decides sliding in the sigma_33 table: chain (its own contacts, self-consistent) or yield "
                 "(the --level contact, the seed's mixed reading of Eq. 19-20)")
      ->check(CLI::IsMember({"chain", "yield"}))
      ->capture_default_str();
  app.add_option("--strain-max", o.strain_max, "largest strain of the tables, in units of e_c")->capture_default_str();
  app.add_option("--strain-points", o.strain_points, "number of strains")->capture_default_str();
  app.add_option("--phi", o.phi, "volume fraction of the sigma_33(e_o) table")->capture_default_str();
  app.add_option("--phi-min", o.phi_min, "smallest volume fraction of the P_Y table")->capture_default_str();
  app.add_option("--phi-max", o.phi_max, "largest volume fraction of the P_Y table")->capture_default_str();
  app.add_option("--phi-points", o.phi_points, "number of volume fractions")->capture_default_str();
  app.add_option("--tolerance", o.tolerance, "relative tolerance of the quadrature check")->capture_default_str();
  app.set_version_flag("--version", std::string("gelmech-theory ") + gelmech::version_string);
  app.footer("Exit codes: 0 done; 1 bad input; 2 bad command line.");
  app.add_flag("--csv", o.csv, "print CSV instead of readable tables");
  app.add_option("--out", o.out, "write one CSV file per table into this directory");
  if (const int rc = gelmech_programs::parse_command_line(app, argc, argv); rc >= 0) return rc;
  check(o);
  try {
    const std::vector<table> tables = compute(o);
    if (!o.out.empty()) {
      std::filesystem::create_directories(o.out);
      for (const table& t : tables) write_csv_atomically(t, o.out);
    } else if (o.csv) {
      for (std::size_t i = 0; i < tables.size(); ++i) {
        std::cout << (i ? "\n" : "") << "# " << tables[i].name << "\n";
        print_csv(tables[i], std::cout);
      }
    } else {
      std::cout << "gelmech-theory " << gelmech::version_string << ": k_t/k_n = " << o.kt_kn << ", mu = " << o.mu
                << ", mu_r = " << o.mu_r << ", m = " << o.m << ", d = " << o.d << ", d_f = " << o.d_f
                << ", d_1 = " << o.d_1 << ", z = " << o.z << ", alpha = " << o.alpha_prefactor << " phi^"
                << num(o.alpha_exponent, 6) << "\n";
      for (const table& t : tables) print_readable(t, std::cout);
    }
  } catch (const gelmech::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return gelmech_programs::exit_error;
  } catch (const std::exception& e) {
    std::cerr << "gelmech-theory: " << e.what() << "\n";
    return gelmech_programs::exit_error;
  }
  return gelmech_programs::exit_ok;
}
