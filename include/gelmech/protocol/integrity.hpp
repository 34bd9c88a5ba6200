// Integrity of a run's saved files: a checksum (XXH3-128, xxHash) over what a file holds and the identity of the
// run that wrote it (the scene's hash, the seed, the contact law and thermostat, gelmech's version). A resumed run
// continues only from files whose checksum matches and whose identity is its own, so a bit flip, a file of
// another seed's run or a checkpoint of another build is refused with a message that says which.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <typeinfo>

#if defined(__GNUG__)
#include <cstdlib>
#include <cxxabi.h>
#include <memory>
#endif

#include <nlohmann/json.hpp>

#ifndef XXH_INLINE_ALL
#define XXH_INLINE_ALL  // xxHash's header-only mode: its functions become static inline, no library is linked
#endif
#include <xxhash.h>

#include "gelmech/core/error.hpp"
#include "gelmech/core/version.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

/// XXH3-128 of a byte string as 32 hexadecimal digits (high half first, as xxhsum --tag -H2 prints it).
inline std::string checksum_hex(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return buf;
}

/// The 16 canonical bytes of XXH3-128 of a byte string (the trailer of a checkpoint).
inline std::string checksum_bytes(std::string_view bytes) {
  XXH128_canonical_t c;
  XXH128_canonicalFromHash(&c, XXH3_128bits(bytes.data(), bytes.size()));
  return std::string(reinterpret_cast<const char*>(c.digest), sizeof c.digest);
}

namespace detail {
/// A readable type name (demangled where the compiler can).
template <class T>
std::string type_name() {
  const char* raw = typeid(T).name();
#if defined(__GNUG__)
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> d(abi::__cxa_demangle(raw, nullptr, nullptr, &status), std::free);
  if (status == 0 && d) return d.get();
#endif
  return raw;
}
}  // namespace detail

/// Who wrote a file: the files of one run carry the same identity, and a resume accepts no other.
struct run_identity {
  std::string scene_hash;  ///< checksum_hex of the scene's JSON without "threads" (results do not depend on it)
  std::uint64_t seed = 0;
  std::string law;         ///< the contact law's type
  std::string thermostat;  ///< the thermostat's type
  std::string version;     ///< gelmech's version

  nlohmann::json to_json() const {
    return {{"scene_hash", scene_hash}, {"seed", seed}, {"law", law}, {"thermostat", thermostat},
            {"gelmech_version", version}};
  }
  /// Reads the fields of to_json(); a missing or mistyped field is gelmech::runtime_error naming `what`.
  static run_identity from_json(const nlohmann::json& j, const std::string& what) {
    run_identity id;
    try {
      id.scene_hash = j.at("scene_hash").get<std::string>();
      id.seed = j.at("seed").get<std::uint64_t>();
      id.law = j.at("law").get<std::string>();
      id.thermostat = j.at("thermostat").get<std::string>();
      id.version = j.at("gelmech_version").get<std::string>();
    } catch (const nlohmann::json::exception&) {
      throw runtime_error("gelmech::protocol: " + what + " carries no valid run identity");
    }
    return id;
  }

  /// "" if `saved` is this identity, else what differs ("was written by a run with seed 2, this run has seed 1").
  std::string mismatch(const run_identity& saved) const {
    auto differs = [](const char* what, const std::string& a, const std::string& b) {
      return std::string("was written by a run with ") + what + " " + a + ", this run has " + b;
    };
    if (saved.version != version) return differs("gelmech version", saved.version, version);
    if (saved.seed != seed) return differs("seed", std::to_string(saved.seed), std::to_string(seed));
    if (saved.scene_hash != scene_hash) return differs("scene hash", saved.scene_hash, scene_hash);
    if (saved.law != law) return differs("law", saved.law, law);
    if (saved.thermostat != thermostat) return differs("thermostat", saved.thermostat, thermostat);
    return "";
  }
};

/// The scene as its identity hashes it: every key but those that change how a run is computed or recorded, not
/// what it computes (threads: bitwise the same at any count; the trajectory keys: files only), so a run may be
/// resumed with more threads or with a trajectory switched on (it then starts at the checkpoint). `snapshot`
/// counts: the results list a snapshot of every target. Without a flocculation stage (flocculate_time = 0) its keys
/// compute nothing and are left out too, so the runs of gelmech before the stage keep their identity.
inline nlohmann::json identity_scene_json(const scene& sc) {
  auto j = to_json(sc);
  for (const char* k : {"threads", "snapshot_every", "snapshot_formats", "log_every", "checkpoint_every"}) j.erase(k);
  if (sc.flocculate_time == 0)
    for (const char* k : {"flocculate_time", "flocculate_until", "flocculate_z", "flocculate_every"}) j.erase(k);
  return j;
}

template <class Law, class Thermostat>
run_identity identity_of(const scene& sc) {
  run_identity id;
  id.scene_hash = checksum_hex(identity_scene_json(sc).dump());
  id.seed = sc.seed;
  id.law = detail::type_name<Law>();
  id.thermostat = detail::type_name<Thermostat>();
  id.version = gelmech::version_string;
  return id;
}

}  // namespace gelmech::protocol
