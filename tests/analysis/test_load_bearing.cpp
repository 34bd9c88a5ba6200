// analysis: the load-bearing set - 20 hand-built contacts whose 95 % set is known by hand, ties, the rounding of
// exact shares, all-zero and negative rises, the net reading, and the matching of contacts between two states.
#include <doctest/doctest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech::analysis;
using analysis_test::message_of;

namespace {

// 14 rising contacts summing to 100, 3 unchanged, 3 unloading (-3.5): net 96.5. Sorted (stable):
// 40(1) 20(6) 10(3) 10(11) 5(0) 5(13) 3(8) 2(14) 1(5) 1(10) 1(15) 1(17) 0.5(7) 0.5(18)
// cumulative: 40 60 70 80 85 90 93 95 96 97 98 99 99.5 100
template <class T>
std::vector<T> rises() {
  return {5, 40, -1, 10, 0, 1, 20, T(0.5), 3, -2, 1, 10, 0, 5, 2, 1, T(-0.5), 1, T(0.5), 0};
}
// particles 0..7 free, 8 and 9 wall; the 95 % set {0 1 3 6 8 11 13 14} touches free particles {0 1 2 3 4}
const std::vector<std::pair<std::size_t, std::size_t>> ends{
    {0, 1}, {1, 2}, {5, 6}, {2, 8}, {6, 7}, {5, 7}, {3, 9}, {0, 5}, {3, 4}, {6, 9},
    {1, 6}, {0, 4}, {7, 8}, {4, 8}, {2, 3}, {2, 7}, {4, 5}, {3, 6}, {0, 7}, {1, 5}};
const std::vector<bool> free_mask{true, true, true, true, true, true, true, true, false, false};

}  // namespace

TEST_CASE_TEMPLATE("analysis::load_bearing: 20 hand-built contacts", T, float, double) {
  const auto r = load_bearing(rises<T>(), ends, free_mask);
  REQUIRE(r.loaded);
  CHECK(r.contacts == 20);
  CHECK(r.rising == 14);
  CHECK(r.unchanged == 3);
  CHECK(r.unloading == 3);
  CHECK(r.positive == T(100));
  CHECK(r.negative == T(-3.5));
  CHECK(r.net == T(96.5));
  CHECK(r.total == T(100));
  // 95 reached exactly by the 8th largest (the slack absorbs the rounding of 0.95 x 100)
  CHECK(r.set_size == 8);
  CHECK(r.set_size_with_ties == 8);
  CHECK(r.contact_fraction == T(0.4));
  CHECK(r.order == std::vector<std::size_t>{1, 6, 3, 11, 0, 13, 8, 14, 5, 10, 15, 17, 7, 18});
  CHECK(r.cumulative[6] == doctest::Approx(0.93));
  CHECK(r.cumulative.back() == doctest::Approx(1));
  std::vector<bool> expect(20, false);
  for (const std::size_t k : {0, 1, 3, 6, 8, 11, 13, 14}) expect[k] = true;
  CHECK(r.in_set == expect);
  CHECK(r.particles_counted == 8);
  CHECK(r.particles_in_set == 5);
  CHECK(r.particle_fraction == T(0.625));
  // the net reading: 0.95 x 96.5 = 91.675, reached by the 7th (93)
  load_bearing_options<T> net;
  net.total = rise_total::net;
  const auto n = load_bearing(rises<T>(), ends, free_mask, net);
  CHECK(n.total == T(96.5));
  CHECK(n.set_size == 7);
  CHECK(n.particles_in_set == 5);
  // contacts only
  CHECK(load_bearing(rises<T>()).set_size == 8);
  CHECK(std::isnan(load_bearing(rises<T>()).particle_fraction));
}

TEST_CASE_TEMPLATE("analysis::load_bearing: ties at the boundary", T, float, double) {
  load_bearing_options<T> o;
  // 85 % = 85 is reached by the first 5 (contact 0, rise 5); contact 13 has the same rise: with ties 6
  o.fraction = T(0.85);
  const auto a = load_bearing(rises<T>(), ends, free_mask, o);
  CHECK(a.set_size == 5);
  CHECK(a.set_size_with_ties == 6);
  CHECK(a.in_set[0]);  // stable order: the earlier of the tied contacts is in the set
  CHECK(!a.in_set[13]);
  CHECK(a.contact_fraction_with_ties == T(0.3));
  // 97 % = 97 is reached by the 10th (rise 1); two more contacts have rise 1
  o.fraction = T(0.97);
  const auto b = load_bearing(rises<T>(), ends, free_mask, o);
  CHECK(b.set_size == 10);
  CHECK(b.set_size_with_ties == 12);
  // the set size does not depend on the input order
  auto rev = rises<T>();
  std::reverse(rev.begin(), rev.end());
  for (const T f : {T(0.5), T(0.85), T(0.95), T(0.97), T(1)}) {
    o.fraction = f;
    CHECK(load_bearing(rev, o).set_size == load_bearing(rises<T>(), o).set_size);
  }
  o.fraction = 1;
  CHECK(load_bearing(rises<T>(), o).set_size == 14);  // every rising contact, none of the others
}

TEST_CASE_TEMPLATE("analysis::load_bearing: exact shares of equal rises despite rounding", T, float, double) {
  // n equal rises x: k/n of the total is reached by exactly k contacts, although x and k/n are not representable
  // and fraction x total rounds. Without the 4 eps slack 576 (float) and 432 (double) of these 3248 cases take
  // one contact too many (measured by setting the slack to 0).
  int wrong = 0;
  for (int n = 2; n <= 30; ++n)
    for (const T x : {T(0.1), T(0.3), T(0.7), T(1) / T(3), T(0.01), T(1.1), T(2.2)})
      for (int k = 1; k <= n; ++k) {
        load_bearing_options<T> o;
        o.fraction = T(k) / T(n);
        const auto res = load_bearing(std::vector<T>(std::size_t(n), x), o);
        wrong += res.set_size == std::size_t(k) && res.set_size_with_ties == std::size_t(n) ? 0 : 1;
      }
  CHECK(wrong == 0);
}

TEST_CASE_TEMPLATE("analysis::load_bearing: all-zero and negative rises", T, float, double) {
  const std::vector<T> zero(20, T(0));
  const auto z = load_bearing(zero, ends, free_mask);
  CHECK(!z.loaded);
  CHECK(z.set_size == 0);
  CHECK(z.contact_fraction == 0);
  CHECK(z.particle_fraction == 0);
  CHECK(z.particles_counted == 8);
  CHECK(z.unchanged == 20);
  CHECK(z.order.empty());
  CHECK(z.cumulative.empty());
  std::vector<T> neg(20, T(-1));
  const auto n = load_bearing(neg);
  CHECK(!n.loaded);
  CHECK(n.negative == T(-20));
  CHECK(n.unloading == 20);
  // one contact takes up 1, another releases 2: loaded in the positive reading (set {0}), not in the net one
  const std::vector<T> mixed{1, -2};
  CHECK(load_bearing(mixed).set_size == 1);
  load_bearing_options<T> o;
  o.total = rise_total::net;
  CHECK(!load_bearing(mixed, o).loaded);
  // bad input
  o = {};
  o.fraction = 0;
  CHECK(message_of([&] { load_bearing(mixed, o); }) == "gelmech::analysis::load_bearing: fraction = 0 must lie in (0, 1]");
  CHECK(message_of([&] { load_bearing(std::vector<T>{1, T(std::nan(""))}); }) ==
        "gelmech::analysis::load_bearing: rises[1] = nan must be finite");
  const std::vector<std::pair<std::size_t, std::size_t>> bad{{0, 1}, {1, 12}};
  CHECK(message_of([&] { load_bearing(mixed, bad, free_mask); })
            .find("endpoints[1] = 12 must be < counted.size() = 10") != std::string::npos);
}

TEST_CASE("analysis::energy_changes: contacts matched by ids across two states") {
  using C = contact_energy<double>;
  auto c = [](std::size_t i, std::size_t j, double e) {
    C x;
    x.i = i;
    x.j = j;
    x.id_i = std::int64_t(i) + 100;
    x.id_j = std::int64_t(j) + 100;
    x.normal = e / 2;
    x.tangential = e / 4;
    x.rolling = e / 4;
    return x;
  };
  const std::vector<C> before{c(1, 2, 1), c(2, 3, 2), c(3, 4, 3)};
  const std::vector<C> after{c(3, 2, 2.5), c(1, 2, 1), c(4, 5, 0.7)};  // (3, 2): the same pair, other orientation
  const auto d = energy_changes(before, after);
  REQUIRE(d.size() == 4);
  CHECK(d[0].rise() == doctest::Approx(0.5));
  CHECK(d[1].rise() == 0);
  CHECK(d[2].before == 0);  // closed during the increment
  CHECK(d[2].rise() == doctest::Approx(0.7));
  CHECK(d[3].id_i == 103);  // opened: falls to 0
  CHECK(d[3].rise() == doctest::Approx(-3));
  std::vector<bool> counted(6, true);
  const auto r = load_bearing(d, counted);
  CHECK(r.rising == 2);
  CHECK(r.unloading == 1);
  CHECK(r.set_size == 2);  // 0.95 x 1.2 needs both
  CHECK(r.particles_in_set == 4);  // 2, 3 and 4, 5
  // the one-call form from the two energy lists
  const auto o = load_bearing(before, after, counted);
  CHECK(o.set_size == 2);
  CHECK(o.positive == doctest::Approx(1.2));
  CHECK(o.negative == doctest::Approx(-3));
  CHECK(o.particle_fraction == doctest::Approx(4.0 / 6));
  // a pair listed twice in one state, or a self-contact, is an error
  const std::vector<C> twice{c(1, 2, 1), c(2, 3, 2), c(2, 1, 3)};
  CHECK(message_of([&] { energy_changes(twice, after); }) ==
        "gelmech::analysis::energy_changes: before[2].id_j = 101 with id_i = 102 repeats the pair of before[0] (each "
        "contact once per state)");
  CHECK(message_of([&] { energy_changes(before, std::vector<C>{c(3, 3, 1)}); }) ==
        "gelmech::analysis::energy_changes: after[0].id_j = 103 must differ from id_i");
}
