// CSV tables (RFC 4180): a writer whose numbers read back bit for bit (max_digits10 significant digits, the
// shortest precision that is exact for every value) and a reader of numeric tables, for tests and for resuming
// a run from its own output. Optional '#' comment lines above the header carry units and provenance.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <locale>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/io/atomic_file.hpp"

namespace gelmech::io {

namespace detail {

/// Numbers in the C locale (no thousands separators, "." as the decimal point) whatever the stream's or the
/// global locale, for the guard's lifetime; the caller's stream gets its locale back.
class classic_locale {
 public:
  explicit classic_locale(std::ostream& os) : os_(os), old_(os.imbue(std::locale::classic())) {}
  classic_locale(const classic_locale&) = delete;
  classic_locale& operator=(const classic_locale&) = delete;
  ~classic_locale() { os_.imbue(old_); }

 private:
  std::ostream& os_;
  std::locale old_;
};

/// A number that reads back to the same value: max_digits10 significant digits; nan, inf, -inf.
template <class T>
void put_number(std::ostream& os, T value) {
  if constexpr (std::is_floating_point_v<T>) {
    if (std::isnan(value)) {
      os << "nan";
    } else if (std::isinf(value)) {
      os << (value > 0 ? "inf" : "-inf");
    } else {
      const auto old = os.precision(std::numeric_limits<T>::max_digits10);
      os << value;
      os.precision(old);
    }
  } else {
    os << +value;  // + prints an int8_t as a number
  }
}

/// Parses a whole field as a double (C locale, nan/inf accepted); false if it is not exactly one number.
inline bool parse_double(const std::string& text, double& out) {
  std::size_t b = 0, e = text.size();
  while (b < e && (text[b] == ' ' || text[b] == '\t')) ++b;
  while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\r')) --e;
  if (b == e) return false;
  std::string t = text.substr(b, e - b);
  std::string lower;
  for (char c : t) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (lower == "nan" || lower == "+nan" || lower == "-nan") {
    out = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (lower == "inf" || lower == "+inf" || lower == "infinity" || lower == "+infinity") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  if (lower == "-inf" || lower == "-infinity") {
    out = -std::numeric_limits<double>::infinity();
    return true;
  }
  std::istringstream is(t);
  is.imbue(std::locale::classic());
  is >> out;  // libstdc++ and libc++ round correctly (strtod)
  if (is.fail()) return false;
  is.peek();
  return is.eof();
}

/// A CSV field, quoted when it holds a separator, a quote, a line break or edge blanks (RFC 4180).
inline void put_field(std::ostream& os, const std::string& s) {
  const bool quote = s.empty() || s.find_first_of(",\"\r\n") != std::string::npos || s.front() == ' ' ||
                     s.back() == ' ' || s.front() == '#';
  if (!quote) {
    os << s;
    return;
  }
  os << '"';
  for (char c : s) {
    if (c == '"') os << '"';
    os << c;
  }
  os << '"';
}

/// Splits one CSV record starting with `line` (quoted fields may hold line breaks: read on from `in`).
inline void split_record(std::istream& in, std::string line, std::vector<std::string>& fields, std::size_t& line_no) {
  fields.clear();
  std::string field;
  bool in_quotes = false;
  for (std::size_t k = 0;; ++k) {
    if (k == line.size()) {
      if (in_quotes) {  // a line break inside a quoted field
        field += '\n';
        if (!std::getline(in, line)) break;
        ++line_no;
        k = std::size_t(-1);
        continue;
      }
      break;
    }
    const char c = line[k];
    if (in_quotes) {
      if (c == '"') {
        if (k + 1 < line.size() && line[k + 1] == '"') {
          field += '"';
          ++k;
        } else {
          in_quotes = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (!(c == '\r' && k + 1 == line.size())) {
      field += c;
    }
  }
  fields.push_back(std::move(field));
}

inline bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace detail

/// A table built in memory and written at once (atomically with save()). Cells are numbers (double written
/// with max_digits10 digits, integers exactly) or strings (quoted as RFC 4180 requires).
class csv_table {
 public:
  using cell = std::variant<double, std::int64_t, std::string>;

  /// `name` only labels error messages ("table 'stress'"); `columns` is the header.
  csv_table(std::string name, std::vector<std::string> columns) : name_(std::move(name)), columns_(std::move(columns)) {
    if (columns_.empty()) throw_invalid_argument("gelmech::io::csv_table", "columns.size()", 0, ("must be > 0 (table '" + name_ + "')").c_str());
  }

  /// A '#' line written above the header (units, parameters, provenance); read_csv skips it.
  void comment(const std::string& text) {
    if (text.find_first_of("\r\n") != std::string::npos)
      throw invalid_argument("gelmech::io::csv_table::comment: table '" + name_ + "': a comment must be one line");
    comments_.push_back(text);
  }

  /// Appends a row; its width must equal the header's. Throws gelmech::invalid_argument naming the table and row.
  void add_row(std::vector<cell> row) {
    if (row.size() != columns_.size())
      throw invalid_argument("gelmech::io::csv_table::add_row: table '" + name_ + "' row " +
                             std::to_string(rows_.size()) + " has " + std::to_string(row.size()) +
                             " values, the header has " + std::to_string(columns_.size()) + " columns");
    rows_.push_back(std::move(row));
  }
  /// Appends a row of numbers (any arithmetic type: float and double are exact in double).
  template <class T, class = std::enable_if_t<std::is_arithmetic_v<T>>>
  void add_row(const std::vector<T>& values) {
    std::vector<cell> row;
    row.reserve(values.size());
    for (const T& v : values) row.push_back(to_cell(v));
    add_row(std::move(row));
  }
  void add_row(std::initializer_list<cell> row) { add_row(std::vector<cell>(row)); }

  const std::string& name() const noexcept { return name_; }
  const std::vector<std::string>& columns() const noexcept { return columns_; }
  std::size_t rows() const noexcept { return rows_.size(); }

  void write(std::ostream& os) const {
    const detail::classic_locale numbers(os);
    for (const auto& c : comments_) os << "# " << c << '\n';
    for (std::size_t k = 0; k < columns_.size(); ++k) {
      if (k) os << ',';
      detail::put_field(os, columns_[k]);
    }
    os << '\n';
    for (const auto& row : rows_) {
      for (std::size_t k = 0; k < row.size(); ++k) {
        if (k) os << ',';
        if (const auto* d = std::get_if<double>(&row[k])) detail::put_number(os, *d);
        else if (const auto* i = std::get_if<std::int64_t>(&row[k])) os << *i;
        else detail::put_field(os, std::get<std::string>(row[k]));
      }
      os << '\n';
    }
  }

  /// Writes the table to `path` through write_file_atomically.
  void save(const std::filesystem::path& path) const {
    write_file_atomically(path, [this](std::ostream& os) { write(os); });
  }

 private:
  template <class T>
  static cell to_cell(T v) {
    if constexpr (std::is_integral_v<T>) return cell(static_cast<std::int64_t>(v));
    else return cell(static_cast<double>(v));
  }

  std::string name_;
  std::vector<std::string> columns_;
  std::vector<std::string> comments_;
  std::vector<std::vector<cell>> rows_;
};

/// A numeric table read back: the header and the rows (integers above 2^53 lose digits in double).
struct csv_data {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  /// Index of a column by name; throws gelmech::invalid_argument if absent.
  std::size_t index(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return k;
    throw invalid_argument("gelmech::io::csv_data::index: no column '" + name + "'");
  }
  /// One column as a vector.
  std::vector<double> column(const std::string& name) const {
    const std::size_t k = index(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(r[k]);
    return out;
  }
};

/// Reads a numeric CSV: '#' lines and blank lines before the header are skipped, then the header, then rows of
/// numbers (nan, inf accepted). Throws gelmech::runtime_error naming the source, the line and the column for a
/// non-numeric cell or a row of the wrong width.
inline csv_data read_csv(std::istream& in, const std::string& source = "<stream>") {
  constexpr const char* where = "gelmech::io::read_csv";
  csv_data d;
  std::vector<std::string> fields;
  std::size_t line_no = 0;
  bool header = false;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    if (detail::blank(line)) continue;
    if (!header && line[line.find_first_not_of(" \t")] == '#') continue;  // comment above the header
    detail::split_record(in, std::move(line), fields, line_no);
    if (!header) {
      d.columns = fields;
      header = true;
      continue;
    }
    if (fields.size() != d.columns.size())
      detail::throw_io(where, source + " line " + std::to_string(line_no) + " has " + std::to_string(fields.size()) +
                                  " fields, the header has " + std::to_string(d.columns.size()));
    std::vector<double> row(fields.size());
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (!detail::parse_double(fields[k], row[k]))
        detail::throw_io(where, source + " line " + std::to_string(line_no) + " column '" + d.columns[k] +
                                    "': '" + fields[k] + "' is not a number");
    d.rows.push_back(std::move(row));
  }
  if (in.bad()) detail::throw_io(where, "reading " + source + " failed");
  if (!header) detail::throw_io(where, source + " has no header line");
  return d;
}

/// Reads a numeric CSV file (see the stream overload).
inline csv_data read_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) detail::throw_io("gelmech::io::read_csv", "cannot open " + detail::quoted(path));
  return read_csv(in, detail::quoted(path));
}

}  // namespace gelmech::io
