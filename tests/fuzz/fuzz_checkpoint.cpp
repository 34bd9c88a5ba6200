// libFuzzer harness: the checkpoint reader behind its checksum. A valid checkpoint of the tiny scene is made once;
// each input edits it (4 bytes: offset; 1 byte: mode; the rest: bytes to write there, or to insert, or a length to
// truncate to) and the checksum is recomputed, so the parser itself — header JSON, counts, records, groups — meets
// the damage, as a file changed by a bug rather than by chance would. Only gelmech::invalid_argument /
// gelmech::runtime_error may come out; a state that is read back is then stepped (it must be a state a run can have).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gelmech/protocol/checkpoint.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/integrity.hpp"

namespace {
namespace gp = gelmech::protocol;
using law = gp::consolidation_law<gelmech::contact::seed_convention>;
using run_t = gp::consolidation<law, gelmech::dem::langevin<double>>;

gp::scene tiny() {
  gp::scene s;
  s.n = 60;
  s.phi_targets = {0.2, 0.26};
  s.max_test_strain = 0.002;
  s.probe_every = 0;
  s.max_hold_steps = 400;
  s.max_relax_steps = 400;
  s.F0 = 0.025;
  s.snapshot = 0;
  return s;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string& valid() {
  static const std::string bytes = [] {
    const auto s = tiny();
    run_t a(s);
    (void)a.advance();  // one target done: particles, contacts with histories, groups
    const auto path = (std::filesystem::temp_directory_path() /
                       ("gelmech_fuzz_valid_" + std::to_string(getpid()) + ".bin")).string();
    gp::write_checkpoint<run_t>(path, s, a.checkpoint(), {"x"});
    std::string b = slurp(path);
    std::filesystem::remove(path);
    return b;
  }();
  return bytes;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 5) return 0;
  const std::string& base = valid();
  const std::size_t body_size = base.size() - gp::detail::checksum_size;
  std::string body = base.substr(0, body_size);
  std::uint32_t off = 0;
  std::memcpy(&off, data, 4);
  const std::size_t at = off % body.size();
  const std::uint8_t mode = data[4] % 3;
  const std::string edit(reinterpret_cast<const char*>(data) + 5, size - 5);
  if (mode == 0) {
    body.replace(at, std::min(edit.size(), body.size() - at), edit.substr(0, body.size() - at));
  } else if (mode == 1) {
    body.insert(at, edit);
  } else {
    body.resize(at);
  }
  const std::string file = body + gp::checksum_bytes(body);
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("gelmech_fuzz_ckpt_" + std::to_string(getpid()) + ".bin")).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(file.data(), static_cast<std::streamsize>(file.size()));
  }
  try {
    const auto back = gp::read_checkpoint<run_t>(path, tiny());
    run_t b(tiny(), back.state);  // a state that reads back must be one a run can continue from
    b.system().state();
  } catch (const gelmech::invalid_argument&) {
  } catch (const gelmech::runtime_error&) {
  }
  return 0;
}
