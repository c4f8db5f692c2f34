// JSON -> Scene. Every value is checked where it is read, so each error can name its exact JSON
// path; what createBody judges (friction ranges, mass rules) is checked afterwards by the same
// validate(BodyDef) it calls, and reported against the body's path.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene_build.h"
#include "tumble/body_def_fields.h"
#include "tumble/enum_names.h"
#include "tumble/internal/validation.h"
#include "tumble/scene.h"
#include "tumble/world_settings_fields.h"

namespace tumble {
namespace {

static_assert(kMaxSceneNameBytes == collision::detail::kMaxNameBytes,
              "a scene file takes exactly the body names World takes");

// Ordered, so that an unknown key is reported in the order the file gives them.
using Json = nlohmann::ordered_json;

// A key comes from the file and may hold anything; printable keeps it from driving a terminal
// when the path is shown.
std::string child(const std::string& path, std::string_view key) {
  const std::string shown = collision::detail::printable(key);
  return path.empty() ? shown : path + "." + shown;
}

std::string element(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string listOf(std::span<const std::string_view> names) {
  std::string out;
  for (std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

class SceneReader {
public:
  explicit SceneReader(std::string source) : source_(std::move(source)) {}

  Scene read(const Json& root) const {
    requireObject(root, "", {"format", "name", "description", "world", "bodies"});
    Scene scene;
    const Json* format = find(root, "format");
    if (!format)
      fail("format", "missing required key (expected \"" + std::string(kSceneFormat) + "\")");
    if (string(*format, "format") != kSceneFormat) {
      fail("format", "unsupported format " + quoted(format->get<std::string>()) +
                         " (this version reads \"" + std::string(kSceneFormat) + "\")");
    }
    if (const Json* v = find(root, "name")) scene.name = text(*v, "name", kMaxSceneNameBytes);
    if (const Json* v = find(root, "description")) {
      scene.description = text(*v, "description", kMaxSceneDescriptionBytes);
    }
    if (const Json* v = find(root, "world")) readWorld(*v, "world", scene);
    if (const Json* v = find(root, "bodies")) {
      if (!v->is_array()) wrongType(*v, "bodies", "an array");
      scene.bodies.reserve(v->size());
      // The command line's CSV tells bodies apart by name alone, so two bodies of one name would
      // make its rows ambiguous. Unnamed bodies are told apart by index.
      std::unordered_map<std::string, std::size_t> firstWithName;
      for (std::size_t i = 0; i < v->size(); ++i) {
        scene.bodies.push_back(readBody((*v)[i], element("bodies", i)));
        const std::string& name = scene.bodies.back().name;
        if (name.empty()) continue;
        if (const auto [first, added] = firstWithName.emplace(name, i); !added) {
          fail(child(element("bodies", i), "name"),
               "duplicate name " + quoted(name) + ", already given to " +
                   element("bodies", first->second) +
                   " (body names in a scene file must be unique)");
        }
      }
    }
    return scene;
  }

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw SceneError(source_, path, reason);
  }

private:
  void readWorld(const Json& world, const std::string& path, Scene& scene) const {
    std::vector<std::string_view> keys{"dt", "duration"};
    forEachField(kWorldSettingsFields, [&](const auto& field) {
      if (field.stored != Stored::Never) keys.push_back(field.key);
    });
    requireObject(world, path, keys);
    if (const Json* v = find(world, "dt")) {
      scene.dt = positive(*v, child(path, "dt"));
      if (scene.dt > kMaxTimeStep) {
        fail(child(path, "dt"),
             "must be at most " + formatNumber(kMaxTimeStep) + " s, got " + formatNumber(scene.dt));
      }
    }
    if (const Json* v = find(world, "duration"))
      scene.duration = positive(*v, child(path, "duration"));
    forEachField(kWorldSettingsFields, [&](const auto& field) {
      if (field.stored == Stored::Never) return;
      if (const Json* v = find(world, field.key))
        field.of(scene.settings) = value(field, *v, child(path, field.key));
    });
  }

  // --- a field of a table, read and checked against its range ---

  template <typename Record>
  double value(const Field<Record, double>& field, const Json& v, const std::string& path) const {
    const double x = number(v, path);
    if (!field.range.contains(x)) {
      fail(path, rangeRequirement(field.range, false) + ", got " + formatNumber(x));
    }
    return x;
  }

  template <typename Record>
  int value(const Field<Record, int>& field, const Json& v, const std::string& path) const {
    return wholeNumber(v, path, static_cast<int>(field.range.low),
                       static_cast<int>(field.range.high));
  }

  template <typename Record>
  Vec3 value(const Field<Record, Vec3>&, const Json& v, const std::string& path) const {
    return vec3(v, path);
  }

  template <typename Record>
  bool value(const Field<Record, bool>&, const Json& v, const std::string& path) const {
    return boolean(v, path);
  }

  template <typename Record, NamedEnum Enum>
  Enum value(const Field<Record, Enum>& field, const Json& v, const std::string& path) const {
    std::string what(field.key);
    std::replace(what.begin(), what.end(), '_', ' ');
    return named<Enum>(v, path, what);
  }

  template <typename Record>
  std::optional<SplittingAxes> value(const Field<Record, std::optional<SplittingAxes>>&,
                                     const Json& v, const std::string& path) const {
    requireArray(v, path, 3);
    SplittingAxes axes{};
    for (std::size_t i = 0; i < 3; ++i) axes[i] = wholeNumber(v[i], element(path, i), 0, 2);
    if (axes[0] == axes[1] || axes[1] == axes[2] || axes[0] == axes[2]) {
      fail(path, "must be an ordering of 0, 1 and 2, each once");
    }
    return axes;
  }

  BodyDef readBody(const Json& body, const std::string& path) const {
    std::vector<std::string_view> keys{"name",
                                       "type",
                                       "shape",
                                       "mass",
                                       "density",
                                       "position",
                                       "orientation",
                                       "linear_velocity",
                                       "angular_velocity"};
    forEachField(kBodyDefFields, [&](const auto& field) { keys.push_back(field.key); });
    requireObject(body, path, keys);
    BodyDef def;
    if (const Json* v = find(body, "name")) {
      def.name = text(*v, child(path, "name"), kMaxSceneNameBytes);
    }
    if (const Json* v = find(body, "type")) {
      def.type = named<BodyType>(*v, child(path, "type"), "body type");
    }
    const Json* shape = find(body, "shape");
    if (!shape) fail(child(path, "shape"), "missing required key (every body needs a shape)");
    readShape(*shape, child(path, "shape"), def);

    const Json* mass = find(body, "mass");
    const Json* density = find(body, "density");
    if (mass && density) fail(child(path, "density"), "give at most one of mass and density");
    if (mass) def.mass = positive(*mass, child(path, "mass"));
    if (density) def.density = positive(*density, child(path, "density"));

    if (const Json* v = find(body, "position")) def.position = vec3(*v, child(path, "position"));
    if (const Json* v = find(body, "orientation")) {
      def.orientation = quaternion(*v, child(path, "orientation"));
    }
    if (const Json* v = find(body, "linear_velocity")) {
      def.linearVelocity = vec3(*v, child(path, "linear_velocity"));
    }
    if (const Json* v = find(body, "angular_velocity")) {
      def.angularVelocity = vec3(*v, child(path, "angular_velocity"));
    }
    // Ranges are validate(BodyDef)'s to judge (negative friction, restitution above 1), in the
    // words createBody uses: see checkScene.
    forEachField(kBodyDefFields, [&](const auto& field) {
      if (const Json* v = find(body, field.key)) field.of(def) = number(*v, child(path, field.key));
    });
    return def;
  }

  void readShape(const Json& shape, const std::string& path, BodyDef& def) const {
    if (!shape.is_object()) wrongType(shape, path, "an object");
    if (shape.size() != 1) {
      fail(path,
           "needs exactly one of sphere, box, cone; got " + std::to_string(shape.size()) + " keys");
    }
    const std::string kind = shape.begin().key();
    const Json& params = shape.begin().value();
    const std::string at = child(path, kind);
    if (kind == "sphere") {
      requireObject(params, at, {"radius", "hollow"});
      def.shape = collision::Sphere{positive(required(params, at, "radius"), child(at, "radius"))};
      if (const Json* v = find(params, "hollow"); v && boolean(*v, child(at, "hollow"))) {
        def.massDistribution = MassDistribution::ThinShell;
      }
    } else if (kind == "box") {
      requireObject(params, at, {"half_extents", "size"});
      const Json* half = find(params, "half_extents");
      const Json* size = find(params, "size");
      if (half && size)
        fail(child(at, "size"), "give exactly one of half_extents and size, not both");
      if (!half && !size) fail(at, "missing required key: half_extents or size");
      const Vec3 extents = half ? positiveVec3(*half, child(at, "half_extents"))
                                : 0.5 * positiveVec3(*size, child(at, "size"));
      def.shape = collision::Box{extents};
    } else if (kind == "cone") {
      requireObject(params, at, {"radius", "height"});
      def.shape = collision::Cone{positive(required(params, at, "radius"), child(at, "radius")),
                                  positive(required(params, at, "height"), child(at, "height"))};
    } else {
      fail(at, "unknown shape " + quoted(kind) + " (expected sphere, box or cone)");
    }
  }

  // --- typed access; each failure names the path ---

  static const Json* find(const Json& object, std::string_view key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const Json& required(const Json& object, const std::string& path, std::string_view key) const {
    const Json* v = find(object, key);
    if (!v) fail(child(path, key), "missing required key");
    return *v;
  }

  void requireObject(const Json& value, const std::string& path,
                     std::initializer_list<std::string_view> keys) const {
    requireObject(value, path, std::span<const std::string_view>(keys.begin(), keys.size()));
  }

  void requireObject(const Json& value, const std::string& path,
                     std::span<const std::string_view> keys) const {
    if (!value.is_object()) wrongType(value, path, "an object");
    for (const auto& [key, unused] : value.items()) {
      bool known = false;
      for (std::string_view k : keys) known = known || k == key;
      if (!known) fail(child(path, key), "unknown key (expected one of " + listOf(keys) + ")");
    }
  }

  [[noreturn]] void wrongType(const Json& value, const std::string& path,
                              std::string_view expected) const {
    fail(path, "expected " + std::string(expected) + ", got " + value.type_name());
  }

  double number(const Json& value, const std::string& path) const {
    if (!value.is_number()) wrongType(value, path, "a number");
    return value.get<double>();
  }

  double positive(const Json& value, const std::string& path) const {
    const double x = number(value, path);
    if (!(x > 0.0)) fail(path, "must be greater than zero, got " + formatNumber(x));
    return x;
  }

  int wholeNumber(const Json& value, const std::string& path, int low, int high) const {
    if (!value.is_number_integer()) wrongType(value, path, "a whole number");
    // Compare in the widest types so that a huge value cannot wrap into range.
    const bool inRange =
        value.is_number_unsigned()
            ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(high) &&
                  value.get<std::uint64_t>() >= static_cast<std::uint64_t>(low)
            : value.get<std::int64_t>() >= low && value.get<std::int64_t>() <= high;
    if (!inRange) {
      fail(path, "must be a whole number from " + std::to_string(low) + " to " +
                     std::to_string(high) + ", got " + value.dump());
    }
    return static_cast<int>(value.get<std::int64_t>());
  }

  bool boolean(const Json& value, const std::string& path) const {
    if (!value.is_boolean()) wrongType(value, path, "true or false");
    return value.get<bool>();
  }

  std::string string(const Json& value, const std::string& path) const {
    if (!value.is_string()) wrongType(value, path, "a string");
    return value.get<std::string>();
  }

  // A string that is shown to people (a name, a description), so it may hold no control
  // character; nlohmann has already refused text that is not UTF-8.
  std::string text(const Json& value, const std::string& path, std::size_t maxBytes) const {
    std::string s = string(value, path);
    const std::string problem = collision::detail::textProblem(s, maxBytes);
    if (!problem.empty()) fail(path, problem + ", got " + quoted(s));
    return s;
  }

  static std::string quoted(std::string_view s) { return collision::detail::quotedForMessage(s); }

  void requireArray(const Json& value, const std::string& path, std::size_t size) const {
    if (!value.is_array())
      wrongType(value, path, "an array of " + std::to_string(size) + " numbers");
    if (value.size() != size) {
      fail(path,
           "expected " + std::to_string(size) + " numbers, got " + std::to_string(value.size()));
    }
  }

  Vec3 vec3(const Json& value, const std::string& path) const {
    requireArray(value, path, 3);
    Vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[Eigen::Index(i)] = number(value[i], element(path, i));
    return v;
  }

  Vec3 positiveVec3(const Json& value, const std::string& path) const {
    requireArray(value, path, 3);
    Vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[Eigen::Index(i)] = positive(value[i], element(path, i));
    return v;
  }

  Quat quaternion(const Json& value, const std::string& path) const {
    requireArray(value, path, 4);
    double c[4];
    for (std::size_t i = 0; i < 4; ++i) c[i] = number(value[i], element(path, i));
    const Quat q(c[0], c[1], c[2], c[3]);
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      fail(path, "must be a unit quaternion [w, x, y, z] (norm within 1e-6 of 1), got norm " +
                     formatNumber(q.norm()));
    }
    return q;
  }

  template <NamedEnum Enum>
  Enum named(const Json& value, const std::string& path, std::string_view what) const {
    const std::string name = string(value, path);
    const std::optional<Enum> found = enumFromName<Enum>(name);
    if (!found) {
      fail(path, "unknown " + std::string(what) + " " + quoted(name) + " (expected one of " +
                     enumNameList<Enum>() + ")");
    }
    return *found;
  }

  std::string source_;
};

// nlohmann's messages start with "[json.exception.parse_error.101] "; the id helps nobody here.
std::string withoutExceptionId(const char* what) {
  std::string message = what;
  if (!message.empty() && message.front() == '[') {
    const std::size_t end = message.find("] ");
    if (end != std::string::npos) message.erase(0, end + 2);
  }
  return message;
}

// Builds the tree itself from nlohmann's SAX events. nlohmann's own callback parser rescans an
// array after each element it adds, so its time grows with the square of the array's length;
// this builder adds each value in constant time. On the way it checks what the tree could not
// show afterwards (nlohmann keeps the last of two equal keys without a word, and in a scene file a
// repeat is always a mistake: a second "mass" meant for another body), and the limits that stop
// a hostile file before it fills memory.
class DocumentBuilder {
public:
  explicit DocumentBuilder(const std::string& source) : source_(source) {}

  Json take() { return std::move(root_); }

  bool null() { return put(Json(nullptr)); }
  bool boolean(bool value) { return put(Json(value)); }
  bool number_integer(Json::number_integer_t value) { return put(Json(value)); }
  bool number_unsigned(Json::number_unsigned_t value) { return put(Json(value)); }
  bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) {
    return put(Json(value));
  }
  bool string(Json::string_t& value) { return put(Json(std::move(value))); }
  // not in JSON text
  bool binary(Json::binary_t& value) { return put(Json::binary(std::move(value))); }
  bool start_object(std::size_t /*unknown size*/) { return open(Json::object()); }
  bool start_array(std::size_t /*unknown size*/) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(Json::string_t& key) {
    Frame& top = stack_.back();
    if (!top.keys.insert(key).second) {
      throw SceneError(source_, child(location(stack_.size() - 1), key),
                       "duplicate key (each key may appear once in an object)");
    }
    top.key = std::move(key);
    return true;
  }

  bool parse_error(std::size_t /*position*/, const std::string& /*last token*/,
                   const Json::exception& e) {
    // parse_error carries "at line L, column C"; out_of_range (a number too large) carries none.
    // The token nlohmann quotes may hold any byte of the file, hence printable.
    throw SceneError(source_, "",
                     "malformed JSON: " +
                         collision::detail::printable(withoutExceptionId(e.what())));
  }

private:
  struct Frame {
    Json value;                              // the object or array being filled
    std::unordered_set<std::string> keys{};  // an object's keys so far
    std::string key{};                       // the member being read, in an object
  };

  bool open(Json container) {
    if (stack_.size() == kMaxSceneDepth) {
      throw SceneError(source_, location(stack_.size()),
                       "nested more than " + std::to_string(kMaxSceneDepth) +
                           " arrays and objects deep (the most a scene file may nest)");
    }
    stack_.push_back(Frame{std::move(container)});
    return true;
  }

  bool close() {
    Json done = std::move(stack_.back().value);
    stack_.pop_back();
    return put(std::move(done));
  }

  bool put(Json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return true;
    }
    Frame& top = stack_.back();
    if (top.value.is_object()) {
      // Straight onto the ordered map's vector: its own insert searches the keys, which the set
      // above has already done.
      top.value.get_ref<Json::object_t&>().emplace_back(std::move(top.key), std::move(value));
    } else {
      Json::array_t& array = top.value.get_ref<Json::array_t&>();
      if (array.size() == kMaxSceneBodies && inBodies()) {
        throw SceneError(source_, "bodies",
                         "more than " + std::to_string(kMaxSceneBodies) +
                             " bodies (the most a scene file may hold)");
      }
      array.push_back(std::move(value));
    }
    return true;
  }

  // Whether the top of the stack is the top-level "bodies" array.
  bool inBodies() const {
    return stack_.size() == 2 && stack_[0].value.is_object() && stack_[0].key == "bodies";
  }

  // The JSON path of the container at depth `depth` (0 is the top-level value).
  std::string location(std::size_t depth) const {
    std::string path;
    for (std::size_t i = 0; i < depth; ++i) {
      path = stack_[i].value.is_object() ? child(path, stack_[i].key)
                                         : element(path, stack_[i].value.size());
    }
    return path;
  }

  const std::string& source_;
  std::vector<Frame> stack_;
  Json root_;
};

// Where byte `offset` of `text` lies, as "line L, column C" counting both from 1.
std::string lineAndColumn(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, offset);
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t lineStart = before.rfind('\n');
  const std::size_t column = lineStart == std::string_view::npos ? offset + 1 : offset - lineStart;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string sizeLimit() {
  return std::to_string(kMaxSceneBytes) + " bytes (" + std::to_string(kMaxSceneBytes >> 20) +
         " MiB)";
}

}  // namespace

Scene parseScene(std::string_view json, std::string_view sourceName) {
  const std::string source(sourceName);
  if (json.size() > kMaxSceneBytes) {
    throw SceneError(source, "",
                     std::to_string(json.size()) + " bytes, more than the " + sizeLimit() +
                         " a scene file may have");
  }
  // nlohmann stops at a NUL byte as at the end of the text, and would take whatever follows it
  // for nothing; a scene file is text, so any NUL is an error.
  if (const std::size_t nul = json.find('\0'); nul != std::string_view::npos) {
    throw SceneError(source, "",
                     "malformed JSON: NUL byte at " + lineAndColumn(json, nul) + " (byte offset " +
                         std::to_string(nul) + ")");
  }
  DocumentBuilder builder(source);
  // Strict: anything but white space after the top-level value is a parse error.
  Json::sax_parse(json.begin(), json.end(), &builder, nlohmann::json::input_format_t::json,
                  /*strict=*/true);
  Scene scene = SceneReader(source).read(builder.take());
  detail::checkScene(scene, source);  // what World would reject, reported now rather than later
  return scene;
}

Scene loadScene(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw SceneError(source, "",
                     std::filesystem::exists(file, ec) ? "not a regular file" : "no such file");
  }
  // Refused before it is read, so that a huge file costs no memory; read in bounded pieces as
  // well, in case it grows meanwhile.
  if (const std::uintmax_t size = std::filesystem::file_size(file, ec);
      !ec && size > kMaxSceneBytes) {
    throw SceneError(source, "",
                     std::to_string(size) + " bytes, more than the " + sizeLimit() +
                         " a scene file may have");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(source, "", "cannot be opened for reading");
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= kMaxSceneBytes && in.read(buffer, sizeof buffer).gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw SceneError(source, "", "cannot read the file");
  return parseScene(text, source);
}

}  // namespace tumble
