#include "granular/scene_match.hpp"

#include <optional>
#include <set>

#include "granular/error.hpp"

namespace granular {
namespace {

using nlohmann::json;

std::optional<std::string> first_difference(const json& a, const json& b, const std::string& at) {
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      std::string token;
      for (char c : k) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      if (!a.contains(k) || !b.contains(k)) return at + "/" + token;
      if (auto d = first_difference(a[k], b[k], at + "/" + token)) return d;
    }
    return std::nullopt;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = first_difference(a[i], b[i], at + "/" + std::to_string(i))) return d;
    return std::nullopt;
  }
  if (a == b) return std::nullopt;  // 1 and 1.0 are equal
  return at.empty() ? "/" : at;
}

// The part of a scene that `keys` compares.
json projection(const json& scene, const SceneKeys& keys) {
  json out = json::object();
  if (keys.compared.empty()) {
    out = scene;
    for (const std::string& p : keys.ignored) {
      const json::json_pointer ptr(p);
      if (out.contains(ptr)) out[ptr.parent_pointer()].erase(ptr.back());
    }
    return out;
  }
  for (const std::string& p : keys.compared) {
    const json::json_pointer ptr(p);
    if (scene.contains(ptr)) out[ptr] = scene[ptr];
  }
  return out;
}

std::string shown(const json& scene, const std::string& pointer) {
  const json::json_pointer ptr(pointer == "/" ? "" : pointer);
  if (!scene.contains(ptr)) return "absent";
  std::string text = scene[ptr].dump();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

}  // namespace

json scene_projection(const json& scene, const std::string& stage) { return projection(scene, scene_keys_of(stage)); }

SceneKeys scene_keys_of(const std::string& stage) {
  if (stage == "initialise")
    return {{"/seed", "/geometry", "/grains/count", "/grains/solid_fraction", "/initialise"}, {}};
  return {{}, {"/name", "/analysis", "/run"}};
}

void check_scene_matches(const h5::File& f, const std::string& stage, const Scene& scene) {
  if (!h5::has_attr(f, "/parameters", "scene_json")) return;
  json stored;
  try {
    stored = json::parse(h5::read_attr_string(f, "/parameters", "scene_json"));
  } catch (const json::exception&) {
    throw InputError(f.path() + ": /parameters@scene_json: not JSON; expected the scene the file was made with");
  }
  // With today's defaults, so that a key the schema gained since is no difference.
  try {
    stored = scene_from_json(stored, f.path()).json;
  } catch (const InputError&) {
    // an older scene the schema no longer takes: compared as stored
  }
  const SceneKeys keys = scene_keys_of(stage);
  const auto differs = first_difference(projection(stored, keys), projection(scene.json, keys), "");
  if (!differs) return;
  std::string leeway;
  for (const std::string& p : keys.ignored) leeway += (leeway.empty() ? "" : ", ") + p;
  throw InputError(f.path() + ": /parameters@scene_json: " + *differs + " is " + shown(stored, *differs) +
                   " in the file but " + shown(scene.json, *differs) + " in " + scene.file +
                   "; expected the scene the file was made with" +
                   (leeway.empty() ? std::string(" (only its keys outside /seed, /geometry, /grains/count, "
                                                 "/grains/solid_fraction, /initialise may differ)")
                                   : " (only " + leeway + " may differ)"));
}

}  // namespace granular
