#include "run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "isolated.h"

namespace bench {
namespace {

bool sane(const std::vector<BodyState>& states) {
  for (const BodyState& s : states) {
    if (!s.position.allFinite() || !s.orientation.coeffs().allFinite() ||
        !s.linearVelocity.allFinite() || !s.angularVelocity.allFinite())
      return false;
    if (s.position.norm() > kFlownOffDistance) return false;
  }
  return true;
}

using Clock = std::chrono::steady_clock;

// A short run's time is at the mercy of whatever else the machine does for those milliseconds:
// it is run again, unobserved, and the fastest repetition kept.
constexpr double kShortRunSeconds = 0.05;
constexpr int kMaxRepeats = 5;

struct Repeat {
  double seconds = 0.0;
  std::vector<Figure> stages;
};

Repeat timeRepeat(EngineAdapter& adapter, const SceneSpec& spec, const std::string& preset,
                  double dt, long steps) {
  adapter.build(spec, preset, dt);
  Clock::duration stepping{};
  for (long i = 0; i < steps; ++i) {
    const Clock::time_point start = Clock::now();
    adapter.step();
    stepping += Clock::now() - start;
  }
  return {std::chrono::duration<double>(stepping).count(), takeStages(adapter)};
}

}  // namespace

std::string csvSafe(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '\n' || c == '\r' || c == '"' || c == ';') c = ' ';
  return text;
}

std::vector<Figure> takeStages(EngineAdapter& adapter) {
  const std::vector<std::string> names = adapter.stageNames();
  const std::vector<double> means = adapter.takeStageMilliseconds();
  std::vector<Figure> stages;
  for (std::size_t i = 0; i < names.size() && i < means.size(); ++i)
    stages.push_back({names[i], means[i]});
  return stages;
}

double readNumber(std::istream& in) {
  std::string line;
  std::getline(in, line);
  return std::stod(line);
}

void writeFigures(std::ostream& out, const std::vector<Figure>& figures) {
  out << figures.size() << '\n';
  for (const Figure& f : figures) out << f.name << '\n' << f.value << '\n';
}

std::vector<Figure> readFigures(std::istream& in) {
  std::vector<Figure> figures(static_cast<std::size_t>(readNumber(in)));
  for (Figure& f : figures) {
    std::getline(in, f.name);
    f.value = readNumber(in);
  }
  return figures;
}

RunResult runScene(EngineAdapter& adapter, const BenchScene& scene, const std::string& preset,
                   double dt, double duration) {
  RunResult run;
  run.engine = adapter.engine();
  run.scene = scene.spec.name;
  run.preset = preset;
  run.dt = dt;
  run.status = "ok";
  const long planned = std::lround(duration / dt);
  Clock::duration stepping{};
  try {
    SceneSpec spec = scene.spec;
    spec.duration = duration;
    std::unique_ptr<Meter> meter = scene.makeMeter(dt, duration);
    adapter.build(spec, preset, dt);
    std::vector<BodyState> states;
    adapter.readStates(states);
    meter->observe(0.0, states);
    for (long i = 1; i <= planned; ++i) {
      const Clock::time_point start = Clock::now();
      adapter.step();
      stepping += Clock::now() - start;
      run.steps = i;
      adapter.readStates(states);
      if (!sane(states)) {
        run.status = "exploded";
        break;
      }
      meter->observe(static_cast<double>(i) * dt, states);
    }
    run.stages = takeStages(adapter);
    run.measurement = meter->result();
    run.wallSeconds = std::chrono::duration<double>(stepping).count();
    if (run.status != "ok") {
      run.measurement.error = std::numeric_limits<double>::infinity();
    } else {
      double spent = run.wallSeconds;
      for (int r = 0; r < kMaxRepeats && spent < kShortRunSeconds; ++r) {
        Repeat again = timeRepeat(adapter, spec, preset, dt, planned);
        if (again.seconds < run.wallSeconds) {
          run.wallSeconds = again.seconds;
          run.stages = std::move(again.stages);
        }
        spent += again.seconds;
      }
    }
  } catch (const std::exception& e) {
    run.status = "error: " + csvSafe(e.what());
    run.measurement.error = std::numeric_limits<double>::quiet_NaN();
  } catch (...) {
    run.status = "error: unknown exception";
    run.measurement.error = std::numeric_limits<double>::quiet_NaN();
  }
  if (run.wallSeconds == 0.0) run.wallSeconds = std::chrono::duration<double>(stepping).count();
  run.simulatedSeconds = static_cast<double>(run.steps) * dt;
  return run;
}

namespace {

// The child's RunResult, one field a line.
std::string serialize(const RunResult& r) {
  std::ostringstream out;
  out.precision(17);
  out << r.steps << '\n'
      << r.status << '\n'
      << r.wallSeconds << '\n'
      << r.simulatedSeconds << '\n'
      << r.measurement.errorName << '\n'
      << r.measurement.errorUnit << '\n'
      << r.measurement.error << '\n';
  writeFigures(out, r.measurement.figures);
  writeFigures(out, r.stages);
  return out.str();
}

void deserialize(const std::string& text, RunResult& r) {
  std::istringstream in(text);
  r.steps = static_cast<long>(readNumber(in));
  std::getline(in, r.status);
  r.wallSeconds = readNumber(in);
  r.simulatedSeconds = readNumber(in);
  std::getline(in, r.measurement.errorName);
  std::getline(in, r.measurement.errorUnit);
  r.measurement.error = readNumber(in);
  r.measurement.figures = readFigures(in);
  r.stages = readFigures(in);
}

}  // namespace

RunResult runSceneIsolated(EngineAdapter& adapter, const BenchScene& scene,
                           const std::string& preset, double dt, double duration,
                           unsigned timeLimitSeconds) {
  RunResult run;
  run.engine = adapter.engine();
  run.scene = scene.spec.name;
  run.preset = preset;
  run.dt = dt;
  const ChildOutcome child =
      runInChild([&] { return serialize(runScene(adapter, scene, preset, dt, duration)); },
                 timeLimitSeconds);
  try {
    if (!child.ok) throw std::runtime_error(child.failure);
    deserialize(child.text, run);
  } catch (const std::exception& e) {
    run.status = csvSafe(e.what());
    run.steps = 0;
    run.measurement.error = std::numeric_limits<double>::quiet_NaN();
  }
  return run;
}

}  // namespace bench
