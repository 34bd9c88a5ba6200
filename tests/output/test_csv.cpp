// io: CSV tables read back bit for bit (extremes, subnormals, signed zero, nan/inf, random bit patterns, float),
// rows of the wrong width are refused naming the table and the row, strings are quoted per RFC 4180, and the
// reader names the line and column of what it cannot read.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <locale>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gelmech/io/csv.hpp"
#include "output/scratch.hpp"

namespace io = gelmech::io;

namespace {
bool same_bits(double a, double b) {
  if (std::isnan(a)) return std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;  // tells -0 from +0
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("io::csv: round trip is exact") {
  using lim = std::numeric_limits<double>;
  std::vector<double> values{0.1,         1.0 / 3.0,     3.141592653589793,           -0.0,          0.0,           lim::denorm_min(),
                             -lim::denorm_min(), lim::min(), lim::max(),     lim::lowest(), lim::epsilon(), 1 + lim::epsilon(),
                             1e300,       -1e-300,       123456789012345678.0, lim::infinity(), -lim::infinity(),
                             lim::quiet_NaN()};
  std::mt19937_64 rng(20240611);
  while (values.size() < 3 * 400) {  // random bit patterns cover every exponent
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isnan(v)) values.push_back(v);
  }
  io::csv_table t("round_trip", {"a", "b", "c"});
  t.comment("units: D, t");
  for (std::size_t r = 0; r < values.size() / 3; ++r)
    t.add_row(std::vector<double>{values[3 * r], values[3 * r + 1], values[3 * r + 2]});

  const auto d = gelmech_test::scratch_dir("csv_round_trip");
  t.save(d / "t.csv");
  const io::csv_data back = io::read_csv(d / "t.csv");
  REQUIRE(back.columns == std::vector<std::string>{"a", "b", "c"});
  REQUIRE(back.rows.size() == values.size() / 3);
  std::size_t mismatches = 0;
  for (std::size_t r = 0; r < back.rows.size(); ++r)
    for (std::size_t c = 0; c < 3; ++c) mismatches += !same_bits(back.rows[r][c], values[3 * r + c]);
  CHECK(mismatches == 0);
  CHECK(same_bits(back.column("b")[1], values[4]));

  // float rows: max_digits10 of double is enough for float too; they come back exactly after the cast.
  io::csv_table tf("floats", {"x"});
  std::vector<float> fv{0.1f, 1.0f / 3.0f, std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max()};
  for (float v : fv) tf.add_row(std::vector<float>{v});
  std::stringstream ss;
  tf.write(ss);
  const auto fb = io::read_csv(ss);
  for (std::size_t k = 0; k < fv.size(); ++k) CHECK(static_cast<float>(fb.rows[k][0]) == fv[k]);
}

namespace {
// A decimal comma and thousands grouping, as de_DE has (built here: the machine need not have that locale).
struct comma_numpunct : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};
}  // namespace

TEST_CASE("io::csv: numbers ignore the stream's and the global locale, the stream keeps its locale") {
  const std::locale comma(std::locale::classic(), new comma_numpunct);
  const std::locale previous = std::locale::global(comma);
  std::ostringstream os;  // imbued with the global locale
  os << 1234.5 << ';';
  io::csv_table t("locale", {"x", "n"});
  t.add_row({1234567.5, std::int64_t(1234567)});
  t.write(os);
  os << 1234.5;
  std::locale::global(previous);
  CHECK(os.str() == "1.234,5;x,n\n1234567.5,1234567\n1.234,5");
  std::istringstream in("x\n1234567.5\n");
  in.imbue(comma);
  CHECK(io::read_csv(in).rows.at(0).at(0) == 1234567.5);
}

TEST_CASE("io::csv: a row of the wrong width is refused, naming the table and the row") {
  io::csv_table t("stress_strain", {"strain", "sigma_33"});
  t.add_row(std::vector<double>{0.0, 0.0});
  const std::string m = message_of([&] { t.add_row(std::vector<double>{0.1, 0.2, 0.3}); });
  CHECK(m == "gelmech::io::csv_table::add_row: table 'stress_strain' row 1 has 3 values, the header has 2 columns");
  CHECK_THROWS_AS(t.add_row(std::vector<double>{0.1}), gelmech::invalid_argument);
  CHECK(t.rows() == 1);
  CHECK_THROWS_AS(io::csv_table("empty", {}), gelmech::invalid_argument);
}

TEST_CASE("io::csv: strings and integers, quoted as RFC 4180 requires") {
  io::csv_table t("mixed", {"name", "n, count", "value"});
  t.add_row({std::string("plain"), std::int64_t(9007199254740993), 0.5});  // 2^53 + 1: integers are exact
  t.add_row({std::string("with, comma"), std::int64_t(-1), 2.0});
  t.add_row({std::string("say \"hi\""), std::int64_t(0), -0.0});
  t.add_row({std::string("#not a comment"), std::int64_t(1), 1.0});
  std::ostringstream os;
  t.write(os);
  CHECK(os.str() ==
        "name,\"n, count\",value\n"
        "plain,9007199254740993,0.5\n"
        "\"with, comma\",-1,2\n"
        "\"say \"\"hi\"\"\",0,-0\n"
        "\"#not a comment\",1,1\n");
}

TEST_CASE("io::csv: the reader skips comments and blank lines, reads quoted headers, names bad cells") {
  std::istringstream ok("# units: D\n# a, b, c: comment with commas\n\n\"t, s\",x\n0,1e-3\n  2 , -inf\n\nnan,5\n");
  const auto d = io::read_csv(ok, "ok.csv");
  CHECK(d.columns == std::vector<std::string>{"t, s", "x"});
  REQUIRE(d.rows.size() == 3);
  CHECK(d.rows[0][1] == 1e-3);
  CHECK(d.rows[1][0] == 2);
  CHECK(d.rows[1][1] == -std::numeric_limits<double>::infinity());
  CHECK(std::isnan(d.rows[2][0]));
  CHECK_THROWS_AS(d.index("y"), gelmech::invalid_argument);

  std::istringstream bad("a,b\n1,2\n3,x4\n");
  CHECK(message_of([&] { io::read_csv(bad, "bad.csv"); }) ==
        "gelmech::io::read_csv: bad.csv line 3 column 'b': 'x4' is not a number");
  std::istringstream narrow("a,b\n1,2\n3\n");
  CHECK(message_of([&] { io::read_csv(narrow, "narrow.csv"); }) ==
        "gelmech::io::read_csv: narrow.csv line 3 has 1 fields, the header has 2");
  std::istringstream trailing("a\n1.5x\n");
  CHECK_THROWS_AS(io::read_csv(trailing), gelmech::runtime_error);
  std::istringstream none("# only a comment\n");
  CHECK_THROWS_AS(io::read_csv(none), gelmech::runtime_error);
  CHECK_THROWS_AS(io::read_csv(std::filesystem::path("/nonexistent/x.csv")), gelmech::runtime_error);
}
