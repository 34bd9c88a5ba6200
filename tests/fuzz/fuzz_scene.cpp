// libFuzzer harness: a scene file. Any bytes: parsed as JSON (with comments, as read_scene_file does), applied to a
// scene, validated, and its derived quantities computed. Only gelmech::invalid_argument may come out (a bad key,
// type or value, named); anything else — another exception, a crash, a sanitizer report — is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "gelmech/protocol/accuracy.hpp"
#include "gelmech/protocol/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (j.is_discarded()) return 0;
  gelmech::protocol::scene s;
  try {
    std::set<std::string> keys;
    gelmech::protocol::apply_json(s, j, &keys);
    s.validate();
    volatile double sink = s.wall_speed() + s.kT() + s.initial_gap() + s.gilabert_number();
    (void)sink;
    (void)gelmech::protocol::describe_accuracy(s);
    (void)gelmech::protocol::to_json(s).dump();
  } catch (const gelmech::invalid_argument&) {
  }
  return 0;
}
