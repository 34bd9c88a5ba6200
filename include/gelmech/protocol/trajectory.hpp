// The run as viewers and analysis tools read it: a trajectory every snapshot_every steps and a time series every
// log_every steps of the run's own system (the decompression probes' copies are not recorded), in the work
// directory beside the measurements:
//   trajectory/trajectory.gsd                   GSD, hoomd schema (OVITO, VMD, freud, gsd.hoomd), frames in id order,
//                                               log/time, log/phi, log/gap, log/sigma_top, log/sigma_bottom
//   trajectory/particles.pvd, particles_<k>.vtp ParaView/OVITO series of the particles (pvd times: simulation time)
//   trajectory/contacts.pvd, contacts_<k>.vtp   the contact network as lines with normal and tangential forces
//   trajectory/contacts_<k>.dump                the same as LAMMPS "dump local" frames
//   timeseries.csv                              wall stresses, phi, energies and contact count per logged step
// snapshot_formats chooses among gsd, vtk (the particle series) and contacts (both contact files). A resumed run
// keeps what was recorded up to its checkpoint and records the rest again (the run is deterministic: the frames
// are the same ones, under the same names).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/contact_forces.hpp"
#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/csv.hpp"
#include "gelmech/io/gsd.hpp"
#include "gelmech/io/lammps_dump.hpp"
#include "gelmech/io/vtk.hpp"
#include "gelmech/protocol/build.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

namespace detail {
inline const std::vector<std::string>& trajectory_types() {
  static const std::vector<std::string> t{"network", "bottom_wall", "top_wall"};  // = group (build.hpp)
  return t;
}
inline const std::vector<std::string>& trajectory_logs() {
  static const std::vector<std::string> l{"time", "phi", "gap", "sigma_top", "sigma_bottom"};
  return l;
}
inline const char* timeseries_header() {
  return "step,time,target,stage,gap,phi,sigma_top,sigma_bottom,kinetic,rotational,normal,tangential,rolling,"
         "cohesion,contacts";
}
}  // namespace detail

/// Records a run's trajectory and time series (see the file comment). Construct it before the run starts
/// (`resume_step`: the checkpoint's step of a resumed run, none for a fresh one), then hand frame() and log() to
/// consolidation::observe with the scene's snapshot_every and log_every.
class trajectory_recorder {
 public:
  trajectory_recorder(const scene& sc, const std::filesystem::path& work, std::optional<std::uint64_t> resume_step,
                      double dt)
      : dir_(work / "trajectory"), series_(work / "timeseries.csv"), dt_(dt) {
    namespace fs = std::filesystem;
    constexpr const char* where = "gelmech::protocol::trajectory_recorder";
    const auto formats = sc.snapshot_format_list();
    for (const auto& f : formats) {
      gsd_ = gsd_ || f == "gsd";
      vtk_ = vtk_ || f == "vtk";
      contacts_ = contacts_ || f == "contacts";
    }
    frames_on_ = sc.snapshot_every > 0;
    log_on_ = sc.log_every > 0;
    std::error_code ec;
    if (!resume_step) {  // a fresh run replaces what an earlier one of this work directory recorded
      fs::remove_all(dir_, ec);
      fs::remove(series_, ec);
    }
    if (frames_on_) {
      fs::create_directories(dir_, ec);
      if (ec) throw runtime_error(std::string(where) + ": cannot create " + dir_.string() + ": " + ec.message());
      const fs::path gsd_path = dir_ / "trajectory.gsd";
      if (gsd_) {
        if (resume_step && fs::exists(gsd_path))
          gsd_file_.emplace(io::gsd_trajectory::resume(gsd_path, detail::trajectory_types(), detail::trajectory_logs(),
                                                       *resume_step));
        else
          gsd_file_.emplace(gsd_path, detail::trajectory_types(), detail::trajectory_logs());
      }
      const double keep = resume_step ? double(*resume_step) * dt_ : -1.0;
      particles_ = io::vtp_series::resume(dir_ / "particles.pvd", keep);
      network_ = io::vtp_series::resume(dir_ / "contacts.pvd", keep);
    }
    if (log_on_) {
      std::vector<std::string> kept;
      if (resume_step) kept = kept_rows(*resume_step);
      io::write_file_atomically(series_, [&](std::ostream& os) {
        os << detail::timeseries_header() << '\n';
        for (const auto& r : kept) os << r << '\n';
      });
      log_file_.open(series_, std::ios::app);
      if (!log_file_) throw runtime_error(std::string(where) + ": cannot append to " + series_.string());
    }
  }

  /// One trajectory frame of the run's system.
  template <class System>
  void frame(const System& s, const run_sample& r) {
    if (!frames_on_) return;
    const auto& p = s.state();
    if (gsd_file_)
      gsd_file_->append(r.step, s.domain(), p, {r.time, r.phi, r.gap, r.sigma_top, r.sigma_bottom});
    if (vtk_) particles_->write(r.time, p, s.contact_numbers());
    if (contacts_) {
      const auto c = dem::contact_forces(s);
      const auto frame_file = network_->write_contacts(r.time, p, c);
      auto dump = frame_file;
      dump.replace_extension(".dump");
      io::write_lammps_dump_local(dump, r.step, p, s.domain(), c);
    }
  }

  /// One row of the time series.
  template <class System>
  void log(const System& s, const run_sample& r) {
    if (!log_on_) return;
    const auto e = s.energies();
    std::size_t contacts = 0;
    s.for_each_contact([&](std::size_t, std::size_t, const auto&, const auto&, const auto*) { ++contacts; });
    std::ostringstream row;
    {
      const io::detail::classic_locale numbers(row);
      row << r.step;
      auto num = [&](double v) {
        row << ',';
        io::detail::put_number(row, v);
      };
      num(r.time);
      row << ',' << r.target << ',' << r.stage;
      for (double v : {r.gap, r.phi, r.sigma_top, r.sigma_bottom, double(e.kinetic), double(e.rotational),
                       double(e.normal), double(e.tangential), double(e.rolling), double(e.cohesion)})
        num(v);
      row << ',' << contacts;
    }
    log_file_ << row.str() << '\n';
    log_file_.flush();
    if (!log_file_) throw runtime_error("gelmech::protocol::trajectory_recorder: writing " + series_.string() + " failed");
  }

  /// What was recorded, relative to the work directory (for the results folder).
  std::vector<std::string> files() const {
    std::vector<std::string> f;
    if (frames_on_) f.push_back("trajectory");
    if (log_on_) f.push_back("timeseries.csv");
    return f;
  }

 private:
  // The complete rows of an earlier time series up to and including step `keep`.
  std::vector<std::string> kept_rows(std::uint64_t keep) const {
    std::vector<std::string> rows;
    std::ifstream in(series_);
    std::string line;
    if (!std::getline(in, line) || line != detail::timeseries_header()) return rows;
    std::size_t columns = 1;
    for (char c : line) columns += c == ',';
    while (std::getline(in, line)) {
      if (in.eof()) break;  // no newline: a row torn by the end of the earlier run
      std::size_t fields = 1;
      for (char c : line) fields += c == ',';
      if (fields != columns) break;
      std::uint64_t step = 0;
      std::istringstream is(line);
      if (!(is >> step) || step > keep) break;
      rows.push_back(line);
    }
    return rows;
  }

  std::filesystem::path dir_, series_;
  double dt_ = 0;
  bool gsd_ = false, vtk_ = false, contacts_ = false, frames_on_ = false, log_on_ = false;
  std::optional<io::gsd_trajectory> gsd_file_;
  std::optional<io::vtp_series> particles_, network_;
  std::ofstream log_file_;
};

}  // namespace gelmech::protocol
