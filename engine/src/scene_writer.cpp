// Scene -> JSON that reads back to the same Scene. Numbers go through nlohmann's shortest
// round-trip formatting, so every double comes back bit for bit. Body keys equal to BodyDef's
// defaults are left out to keep saved files short; the world keys a scene always had are always
// written, so a saved file says exactly how it runs, and the other settings when they differ from
// their defaults (kWorldSettingsFields says which are which).

#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>

#include <nlohmann/json.hpp>

#include "tumble/body_def_fields.h"
#include "tumble/enum_names.h"
#include "tumble/internal/validation.h"
#include "tumble/scene.h"
#include "tumble/world_settings_fields.h"

namespace tumble {
namespace {

using Json = nlohmann::ordered_json;

Json array(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// Equal including the sign of zero, so that leaving out a "default" -0.0 loses nothing.
bool same(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }
bool same(const Vec3& a, const Vec3& b) {
  return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z());
}

[[noreturn]] void unsupported(const std::string& field, const std::string& reason) {
  throw Error(field + ": " + reason);
}

// Text the reader would refuse (and that nlohmann could not even write, if it is not UTF-8).
void requireText(const std::string& text, std::size_t maxBytes, const std::string& field) {
  const std::string problem = collision::detail::textProblem(text, maxBytes);
  if (!problem.empty()) {
    tumble::detail::throwField(field, collision::detail::quotedForMessage(text), problem);
  }
}

// What the reader checks across bodies: how many there are, and that each name is unique.
void requireReadableBodies(const std::vector<BodyDef>& bodies) {
  if (bodies.size() > kMaxSceneBodies) {
    tumble::detail::throwField("bodies", bodies.size(),
                               "a scene file may hold at most " + std::to_string(kMaxSceneBodies) +
                                   " bodies");
  }
  std::unordered_map<std::string, std::size_t> firstWithName;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string field = "bodies[" + std::to_string(i) + "].name";
    const std::string& name = bodies[i].name;
    requireText(name, kMaxSceneNameBytes, field);
    if (name.empty()) continue;
    if (const auto [first, added] = firstWithName.emplace(name, i); !added) {
      tumble::detail::throwField(field, collision::detail::quotedForMessage(name),
                                 "already the name of bodies[" + std::to_string(first->second) +
                                     "]; body names in a scene file must be unique");
    }
  }
}

bool same(int a, int b) { return a == b; }
bool same(bool a, bool b) { return a == b; }
template <NamedEnum Enum>
bool same(Enum a, Enum b) {
  return a == b;
}
bool same(const std::optional<SplittingAxes>& a, const std::optional<SplittingAxes>& b) {
  return a == b;
}

Json value(double v) { return v; }
Json value(int v) { return v; }
Json value(bool v) { return v; }
Json value(const Vec3& v) { return array(v); }
template <NamedEnum Enum>
Json value(Enum v) {
  return nameOf(v);
}
Json value(const std::optional<SplittingAxes>& axes) {
  return Json::array({(*axes)[0], (*axes)[1], (*axes)[2]});
}

Json worldJson(const Scene& scene) {
  const WorldSettings defaults;
  Json world = Json::object();
  forEachField(kWorldSettingsFields, [&](const auto& field) {
    const auto& v = field.of(scene.settings);
    const bool written = field.stored == Stored::Always ||
                         (field.stored == Stored::WhenChanged && !same(v, field.of(defaults)));
    if (written) world[field.key] = value(v);
    // The step follows gravity, where the format's files have always had it.
    if (field.key == "gravity") {
      world["dt"] = scene.dt;
      world["duration"] = scene.duration;
    }
  });
  return world;
}

Json shapeJson(const BodyDef& def, const std::string& path) {
  const bool hollow = def.massDistribution == MassDistribution::ThinShell;
  if (hollow && !std::holds_alternative<collision::Sphere>(def.shape)) {
    unsupported(path + ".shape", "a thin shell exists for spheres only");
  }
  Json shape = Json::object();
  if (const auto* sphere = std::get_if<collision::Sphere>(&def.shape)) {
    Json params = {{"radius", sphere->radius}};
    if (hollow) params["hollow"] = true;
    shape["sphere"] = params;
  } else if (const auto* box = std::get_if<collision::Box>(&def.shape)) {
    shape["box"] = {{"half_extents", array(box->halfExtents)}};
  } else if (const auto* cone = std::get_if<collision::Cone>(&def.shape)) {
    shape["cone"] = {{"radius", cone->radius}, {"height", cone->height}};
  }
  return shape;
}

Json bodyJson(const BodyDef& def, const std::string& path) {
  if (def.massProperties) {
    unsupported(path + ".mass_properties",
                "the scene format takes mass or density, not an inertia");
  }
  const BodyDef d;
  Json body = Json::object();
  body["name"] = def.name;
  body["type"] = nameOf(def.type);
  body["shape"] = shapeJson(def, path);
  if (def.mass) body["mass"] = *def.mass;
  if (def.density) body["density"] = *def.density;
  body["position"] = array(def.position);
  const Quat& q0 = d.orientation;
  const Quat& q = def.orientation;
  if (!same(q.w(), q0.w()) || !same(q.vec(), q0.vec())) {
    body["orientation"] = Json::array({q.w(), q.x(), q.y(), q.z()});
  }
  if (!same(def.linearVelocity, d.linearVelocity))
    body["linear_velocity"] = array(def.linearVelocity);
  if (!same(def.angularVelocity, d.angularVelocity))
    body["angular_velocity"] = array(def.angularVelocity);
  forEachField(kBodyDefFields, [&](const auto& field) {
    if (!same(field.of(def), field.of(d))) body[field.key] = field.of(def);
  });
  return body;
}

// Arrays of plain values, and objects made only of such, go on one line when short enough;
// everything else is indented one member a line, so that a scene file diffs well.
bool fitsOnOneLine(const Json& value) {
  if (value.is_array()) {
    for (const auto& member : value) {
      if (member.is_structured()) return false;
    }
  } else if (value.is_object()) {
    for (const auto& member : value) {
      if (!fitsOnOneLine(member)) return false;
    }
  }
  return true;
}

void writeInline(std::string& out, const Json& value) {
  if (value.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i) out += ", ";
      writeInline(out, value[i]);
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, member] : value.items()) {
      if (!first) out += ", ";
      first = false;
      out += Json(key).dump() + ": ";
      writeInline(out, member);
    }
    out += '}';
  } else {
    out += value.dump();
  }
}

void writePretty(std::string& out, const Json& value, int indent) {
  if (!value.is_structured()) {
    out += value.dump();
    return;
  }
  if (value.empty() || fitsOnOneLine(value)) {
    std::string line;
    writeInline(line, value);
    if (line.size() + std::size_t(indent) <= 100 || value.empty()) {
      out += line;
      return;
    }
  }
  const std::string pad(std::size_t(indent + 2), ' ');
  const bool object = value.is_object();
  out += object ? "{\n" : "[\n";
  bool first = true;
  for (const auto& [key, member] : value.items()) {
    if (!first) out += ",\n";
    first = false;
    out += pad;
    if (object) out += Json(key).dump() + ": ";
    writePretty(out, member, indent + 2);
  }
  out += '\n' + std::string(std::size_t(indent), ' ') + (object ? '}' : ']');
}

}  // namespace

std::string toJson(const Scene& scene) {
  requireText(scene.name, kMaxSceneNameBytes, "name");
  requireText(scene.description, kMaxSceneDescriptionBytes, "description");
  requireReadableBodies(scene.bodies);
  std::string out;
  try {
    Json root = Json::object();
    root["format"] = kSceneFormat;
    root["name"] = scene.name;
    root["description"] = scene.description;
    root["world"] = worldJson(scene);
    Json bodies = Json::array();
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      bodies.push_back(bodyJson(scene.bodies[i], "bodies[" + std::to_string(i) + "]"));
    }
    root["bodies"] = std::move(bodies);
    writePretty(out, root, 0);
  } catch (const nlohmann::json::exception& e) {
    // The checks above leave nlohmann nothing to refuse; should one ever be missed, the caller
    // still gets the one exception type Tumble throws.
    throw Error("scene: cannot be written as JSON: " + collision::detail::printable(e.what()));
  }
  out += '\n';
  return out;
}

void saveScene(const Scene& scene, const std::filesystem::path& file) {
  const std::string text = toJson(scene);  // may throw: then the file is not touched
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error("scene file = " + file.string() + ": cannot be written");
}

}  // namespace tumble
