// VTK XML output for ParaView and OVITO: one PolyData file (.vtp) per frame with the particles as points (one
// vertex cell each, so every representation shows them) and their data as point arrays, and a ParaView
// collection (.pvd) that makes a time series of them. ASCII with max_digits10 digits: exact, and readable by
// every vtkXMLPolyDataReader since VTK 5 (the format is VTK's "XML File Formats", version 0.1).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/contact_forces.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/csv.hpp"
#include "gelmech/io/particle_column.hpp"

namespace gelmech::io {

namespace detail {

template <class Real>
constexpr const char* vtk_float_type() {
  return std::is_same_v<Real, float> ? "Float32" : "Float64";  // long double: Float64 (VTK has no wider type)
}

/// Text safe inside an XML attribute value.
inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

inline const std::vector<std::string>& vtp_standard_arrays() {
  static const std::vector<std::string> a{"radius", "velocity", "coordination", "id", "group"};
  return a;
}

/// A point-data array: `get(i)` gives component values of point i, `per` values per point.
template <class F>
void vtk_array(std::ostream& os, const char* type, const std::string& name, int per, std::size_t n, F&& get) {
  os << "        <DataArray type=\"" << type << "\" Name=\"" << xml_escape(name) << '"';
  if (per != 1) os << " NumberOfComponents=\"" << per << '"';
  os << " format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    os << "          ";
    get(os, i);
    os << '\n';
  }
  os << "        </DataArray>\n";
}

/// The opening of a PolyData document, with FieldData TimeValue when `time` is finite.
inline void vtp_head(std::ostream& os, double time) {
  os << "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <PolyData>\n";
  if (std::isfinite(time)) {
    os << "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">";
    put_number(os, time);
    os << "</DataArray>\n    </FieldData>\n";
  }
}

}  // namespace detail

/// Writes a .vtp document to a stream (no validation: write_vtp validates first). Points: positions x;
/// point data: radius, velocity (3 components), coordination (Int32, when given), id (Int64), group (Int32),
/// then each extra column as a Float64 scalar array. FieldData TimeValue holds `time` when it is finite.
template <class Real>
void write_vtp_document(std::ostream& os, const dem::particles<Real>& p, const std::vector<int>& coordination = {},
                        const std::vector<particle_column>& extra = {}, double time = std::nan("")) {
  const std::size_t n = p.size();
  const char* real = detail::vtk_float_type<Real>();
  const detail::classic_locale numbers(os);
  detail::vtp_head(os, time);
  os << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
     << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  detail::vtk_array(os, real, "radius", 1, n, [&](std::ostream& o, std::size_t i) { detail::put_number(o, p.radius[i]); });
  detail::vtk_array(os, real, "velocity", 3, n, [&](std::ostream& o, std::size_t i) {
    for (int k = 0; k < 3; ++k) {
      if (k) o << ' ';
      detail::put_number(o, p.v[3 * i + k]);
    }
  });
  if (!coordination.empty())
    detail::vtk_array(os, "Int32", "coordination", 1, n, [&](std::ostream& o, std::size_t i) { o << coordination[i]; });
  detail::vtk_array(os, "Int64", "id", 1, n, [&](std::ostream& o, std::size_t i) { o << p.id[i]; });
  detail::vtk_array(os, "Int32", "group", 1, n, [&](std::ostream& o, std::size_t i) { o << p.group[i]; });
  for (const auto& c : extra)
    detail::vtk_array(os, "Float64", c.name, 1, n, [&](std::ostream& o, std::size_t i) { detail::put_number(o, c.values[i]); });
  os << "      </PointData>\n      <Points>\n";
  detail::vtk_array(os, real, "position", 3, n, [&](std::ostream& o, std::size_t i) {
    for (int k = 0; k < 3; ++k) {
      if (k) o << ' ';
      detail::put_number(o, p.x[3 * i + k]);
    }
  });
  os << "      </Points>\n      <Verts>\n";  // vertex cell i holds point i
  detail::vtk_array(os, "Int64", "connectivity", 1, n, [](std::ostream& o, std::size_t i) { o << i; });
  detail::vtk_array(os, "Int64", "offsets", 1, n, [](std::ostream& o, std::size_t i) { o << i + 1; });
  os << "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

/// Writes a .vtp file atomically (see write_vtp_document for its arrays). `coordination` (empty = not written)
/// is e.g. system::contact_numbers(); `time` (NaN = none) is stored as FieldData TimeValue.
/// Throws gelmech::invalid_argument for arrays whose size is not N, gelmech::runtime_error for I/O failures.
template <class Real>
void write_vtp(const std::filesystem::path& path, const dem::particles<Real>& p, const std::vector<int>& coordination = {},
               const std::vector<particle_column>& extra = {}, double time = std::nan("")) {
  constexpr const char* where = "gelmech::io::write_vtp";
  detail::check_particles(where, p);
  detail::check_coordination(where, coordination, p.size());
  detail::check_columns(where, extra, p.size(), detail::vtp_standard_arrays());
  write_file_atomically(path, [&](std::ostream& os) { write_vtp_document(os, p, coordination, extra, time); });
}

/// Writes the contact network as a .vtp document: one line cell per contact, from the centre of i to the centre
/// of the image of j it touches (so no line spans a periodic box), with cell data normal_force (> 0 repulsive),
/// tangential_force, overlap, id_i and id_j. `p` gives the centres (the contacts' i and j index it).
template <class Real>
void write_contact_vtp_document(std::ostream& os, const dem::particles<Real>& p,
                                const std::vector<dem::contact_force<Real>>& contacts, double time = std::nan("")) {
  const std::size_t n = contacts.size();
  const char* real = detail::vtk_float_type<Real>();
  const detail::classic_locale numbers(os);
  detail::vtp_head(os, time);
  os << "    <Piece NumberOfPoints=\"" << 2 * n << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << n
     << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        "      <CellData Scalars=\"normal_force\">\n";
  auto cell = [&](const char* type, const char* name, auto get) {
    detail::vtk_array(os, type, name, 1, n, [&](std::ostream& o, std::size_t c) { get(o, contacts[c]); });
  };
  cell(real, "normal_force", [](std::ostream& o, const auto& c) { detail::put_number(o, c.normal); });
  cell(real, "tangential_force", [](std::ostream& o, const auto& c) { detail::put_number(o, c.tangential); });
  cell(real, "overlap", [](std::ostream& o, const auto& c) { detail::put_number(o, c.overlap); });
  cell("Int64", "id_i", [](std::ostream& o, const auto& c) { o << c.id_i; });
  cell("Int64", "id_j", [](std::ostream& o, const auto& c) { o << c.id_j; });
  os << "      </CellData>\n      <Points>\n";
  detail::vtk_array(os, real, "position", 3, 2 * n, [&](std::ostream& o, std::size_t q) {
    const auto& c = contacts[q / 2];
    for (int k = 0; k < 3; ++k) {
      if (k) o << ' ';
      const Real xi = p.x[3 * c.i + k];
      detail::put_number(o, q % 2 == 0 ? xi : Real(xi + c.branch[k]));
    }
  });
  os << "      </Points>\n      <Lines>\n";  // line c joins points 2c and 2c + 1
  detail::vtk_array(os, "Int64", "connectivity", 1, 2 * n, [](std::ostream& o, std::size_t q) { o << q; });
  detail::vtk_array(os, "Int64", "offsets", 1, n, [](std::ostream& o, std::size_t c) { o << 2 * (c + 1); });
  os << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

/// Writes the contact network atomically (see write_contact_vtp_document). Throws gelmech::invalid_argument for
/// a contact whose particle index is not in `p`, gelmech::runtime_error for I/O failures.
template <class Real>
void write_contact_vtp(const std::filesystem::path& path, const dem::particles<Real>& p,
                       const std::vector<dem::contact_force<Real>>& contacts, double time = std::nan("")) {
  constexpr const char* where = "gelmech::io::write_contact_vtp";
  detail::check_particles(where, p);
  for (std::size_t c = 0; c < contacts.size(); ++c)
    if (contacts[c].i >= p.size() || contacts[c].j >= p.size())
      throw_invalid_argument(where, ("contacts[" + std::to_string(c) + "] particle index").c_str(),
                             std::max(contacts[c].i, contacts[c].j), ("must be < N = " + std::to_string(p.size())).c_str());
  write_file_atomically(path, [&](std::ostream& os) { write_contact_vtp_document(os, p, contacts, time); });
}

/// One data set of a ParaView collection: its time and its file (relative paths are relative to the .pvd).
struct pvd_entry {
  double time;
  std::filesystem::path file;
};

/// Writes a ParaView .pvd collection atomically: ParaView (File > Open) plays its files as a time series.
/// Times must be finite; entries are written in the given order.
inline void write_pvd(const std::filesystem::path& path, const std::vector<pvd_entry>& entries) {
  constexpr const char* where = "gelmech::io::write_pvd";
  for (std::size_t k = 0; k < entries.size(); ++k) {
    require_finite(where, ("entries[" + std::to_string(k) + "].time").c_str(), entries[k].time);
    if (entries[k].file.empty()) throw invalid_argument(std::string(where) + ": entries[" + std::to_string(k) + "].file is empty");
  }
  write_file_atomically(path, [&](std::ostream& os) {
    const detail::classic_locale numbers(os);
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n";
    for (const auto& e : entries) {
      os << "    <DataSet timestep=\"";
      detail::put_number(os, e.time);
      os << "\" group=\"\" part=\"0\" file=\"" << detail::xml_escape(e.file.generic_string()) << "\"/>\n";
    }
    os << "  </Collection>\n</VTKFile>\n";
  });
}

/// A time series of .vtp frames with its .pvd: frame k goes to `<stem>_<k, 6 digits>.vtp` beside the .pvd,
/// which is rewritten (atomically, it is small) after every frame, so it is always a complete, loadable series.
/// A new series starts empty: an existing .pvd of the same name is replaced at the first frame.
class vtp_series {
 public:
  explicit vtp_series(std::filesystem::path pvd_path) : pvd_(std::move(pvd_path)) {
    if (!pvd_.has_filename() || pvd_.stem().empty())
      throw invalid_argument("gelmech::io::vtp_series: pvd_path = '" + pvd_.string() + "' names no file");
  }

  /// Writes the next frame and the updated collection; returns the frame's path.
  template <class Real>
  std::filesystem::path write(double time, const dem::particles<Real>& p, const std::vector<int>& coordination = {},
                              const std::vector<particle_column>& extra = {}) {
    return add(time, [&](const std::filesystem::path& f) { write_vtp(f, p, coordination, extra, time); });
  }

  /// The same for a contact network frame (write_contact_vtp).
  template <class Real>
  std::filesystem::path write_contacts(double time, const dem::particles<Real>& p,
                                       const std::vector<dem::contact_force<Real>>& contacts) {
    return add(time, [&](const std::filesystem::path& f) { write_contact_vtp(f, p, contacts, time); });
  }

  /// Continues the series of an existing .pvd written by this class: keeps its frames with time <= keep_through
  /// (a run resumed from a checkpoint at that time writes the later ones again, under the same names).
  /// A missing .pvd continues nothing: the series starts empty.
  static vtp_series resume(std::filesystem::path pvd_path, double keep_through) {
    vtp_series s(std::move(pvd_path));
    std::ifstream in(s.pvd_);
    std::string line;
    while (in && std::getline(in, line)) {
      const auto t = line.find("timestep=\""), f = line.find("file=\"");
      if (t == std::string::npos || f == std::string::npos) continue;
      const std::size_t t0 = t + 10, f0 = f + 6;
      const double time = std::stod(line.substr(t0, line.find('"', t0) - t0));
      if (!(time <= keep_through)) break;
      s.entries_.push_back({time, line.substr(f0, line.find('"', f0) - f0)});
    }
    return s;
  }

  const std::filesystem::path& pvd_path() const noexcept { return pvd_; }
  const std::vector<pvd_entry>& entries() const noexcept { return entries_; }

 private:
  template <class Write>
  std::filesystem::path add(double time, Write&& write_frame) {
    require_finite("gelmech::io::vtp_series::write", "time", time);
    std::string number = std::to_string(entries_.size());
    if (number.size() < 6) number.insert(0, 6 - number.size(), '0');
    const std::filesystem::path name = pvd_.stem().string() + "_" + number + ".vtp";
    const std::filesystem::path frame = pvd_.parent_path() / name;
    write_frame(frame);
    entries_.push_back({time, name});
    try {
      write_pvd(pvd_, entries_);
    } catch (...) {
      entries_.pop_back();  // the collection on disk still lists the previous frames
      throw;
    }
    return frame;
  }

  std::filesystem::path pvd_;
  std::vector<pvd_entry> entries_;
};

}  // namespace gelmech::io
