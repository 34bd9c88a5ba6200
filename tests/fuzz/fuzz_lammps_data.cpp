// libFuzzer harness: a LAMMPS data file (atom_style sphere), as gelmech reads the engines' and its own. Only
// gelmech::invalid_argument / gelmech::runtime_error (a message naming the line) may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "gelmech/io/lammps_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto d = gelmech::io::parse_lammps_data<double>(text, "fuzz.data");
    volatile std::size_t sink = d.particles.size();
    (void)sink;
  } catch (const gelmech::invalid_argument&) {
  } catch (const gelmech::runtime_error&) {
  }
  return 0;
}
