// core: "did you mean" (gelmech::nearest_name), shared by the scene parser and the programs' command lines.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "gelmech/core/nearest_name.hpp"

TEST_CASE("core::edit_distance: insertions, deletions and substitutions, case folded") {
  CHECK(gelmech::edit_distance("", "") == 0);
  CHECK(gelmech::edit_distance("seed", "seeds") == 1);   // insertion
  CHECK(gelmech::edit_distance("seeds", "seed") == 1);   // deletion
  CHECK(gelmech::edit_distance("sead", "seed") == 1);    // substitution
  CHECK(gelmech::edit_distance("kitten", "sitting") == 3);
  CHECK(gelmech::edit_distance("PHI0", "phi0") == 0);
  CHECK(gelmech::edit_distance("ab", "ba") == 2);        // no transpositions
}

TEST_CASE("core::nearest_name: a unique prefix, else few enough edits, else nothing") {
  const std::vector<std::string> options{"seeds", "jobs", "out", "resume", "keep-work", "no-figures", "preset"};
  CHECK(gelmech::nearest_name("seds", options) == "seeds");
  CHECK(gelmech::nearest_name("resum", options) == "resume");      // the only option it begins
  CHECK(gelmech::nearest_name("no-figure", options) == "no-figures");
  CHECK(gelmech::nearest_name("keepwork", options) == "keep-work");
  CHECK(gelmech::nearest_name("pre", options) == "preset");
  CHECK(gelmech::nearest_name("xyzzy", options).empty());          // 5 edits from everything
  CHECK(gelmech::nearest_name("ot", options) == "out");            // one edit allowed even for short names
  CHECK(gelmech::nearest_name("o", options).empty());              // one letter is too little to guess from
  // two options share the prefix: no prefix match, and both are too far
  CHECK(gelmech::nearest_name("ke", std::vector<std::string>{"keep", "kernel"}).empty());
  CHECK(gelmech::nearest_name("seed", std::vector<std::string>{}).empty());
}
