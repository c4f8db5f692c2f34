#include "csv_output.h"

#include <algorithm>
#include <iomanip>
#include <stdexcept>

namespace bench {
namespace {

std::ofstream open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << std::setprecision(17);
  return out;
}

// Free text (answers, descriptions) keeps its commas: the field is quoted as RFC 4180 says.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + '"';
}

std::string stem(const std::string& path) {
  const std::string suffix = ".csv";
  if (path.size() > suffix.size() &&
      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size());
  return path;
}

}  // namespace

CsvOutput::CsvOutput(const std::string& runsPath,
                     const std::vector<std::unique_ptr<EngineAdapter>>& adapters)
    : runs_(open(runsPath)),
      scaling_(open(stem(runsPath) + "-scaling.csv")),
      info_(open(stem(runsPath) + "-info.csv")) {
  for (const auto& adapter : adapters)
    for (const std::string& name : adapter->stageNames())
      if (std::find(stageColumns_.begin(), stageColumns_.end(), name) == stageColumns_.end())
        stageColumns_.push_back(name);
  std::string stages;
  for (const std::string& name : stageColumns_) stages += ",stage_" + name + "_ms";
  runs_ << "engine,scene,preset,dt,steps,status,wall_s,wall_s_per_sim_s,ms_per_step,error_name,"
           "error_unit,error,figures"
        << stages << '\n';
  scaling_ << "engine,bodies,steps,ms_per_step,ms_per_step_per_body,status" << stages << '\n';
  info_ << "record,engine,scene,name,value\n";
}

void CsvOutput::write(const RunResult& run) {
  const double perSim = run.simulatedSeconds > 0.0 ? run.wallSeconds / run.simulatedSeconds : 0.0;
  const double msPerStep =
      run.steps > 0 ? 1e3 * run.wallSeconds / static_cast<double>(run.steps) : 0.0;
  runs_ << run.engine << ',' << run.scene << ',' << run.preset << ',' << run.dt << ',' << run.steps
        << ',' << run.status << ',' << run.wallSeconds << ',' << perSim << ',' << msPerStep << ','
        << run.measurement.errorName << ',' << run.measurement.errorUnit << ','
        << run.measurement.error << ',';
  for (std::size_t i = 0; i < run.measurement.figures.size(); ++i)
    runs_ << (i ? ";" : "") << run.measurement.figures[i].name << '='
          << run.measurement.figures[i].value;
  writeStages(runs_, run.stages);
  runs_ << '\n' << std::flush;
}

void CsvOutput::write(const ScalingPoint& point) {
  scaling_ << point.engine << ',' << point.bodies << ',' << point.steps << ',' << point.msPerStep
           << ',' << point.msPerStep / point.bodies << ',' << point.status;
  writeStages(scaling_, point.stages);
  scaling_ << '\n' << std::flush;
}

// A stage the row's engine does not time is left blank, never written as 0.
void CsvOutput::writeStages(std::ostream& out, const std::vector<Figure>& stages) const {
  for (const std::string& column : stageColumns_) {
    out << ',';
    for (const Figure& stage : stages)
      if (stage.name == column) out << stage.value;
  }
}

void CsvOutput::info(const std::string& record, const std::string& engine, const std::string& scene,
                     const std::string& name, const std::string& value) {
  info_ << record << ',' << engine << ',' << scene << ',' << quoted(name) << ',' << quoted(value)
        << '\n';
}

void CsvOutput::writeInfo(const std::vector<std::unique_ptr<EngineAdapter>>& adapters,
                          const std::vector<BenchScene>& scenes) {
  for (const BenchScene& scene : scenes) {
    const SceneNeeds& n = scene.spec.needs;
    info("scene", "", scene.spec.name, "answer", scene.answer);
    info("scene", "", scene.spec.name, "bodies", std::to_string(scene.spec.bodies.size()));
    // Only bodies with unequal principal moments have a gyroscopic term to integrate.
    int anisotropic = 0;
    for (const BodySpec& body : scene.spec.bodies) {
      const Eigen::Vector3d& I = body.principalInertia;
      if (body.mass > 0.0 && (I.maxCoeff() - I.minCoeff()) > 1e-12 * I.maxCoeff()) ++anisotropic;
    }
    info("scene", "", scene.spec.name, "anisotropic_bodies", std::to_string(anisotropic));
    info("needs", "", scene.spec.name, "contacts", n.contacts ? "1" : "0");
    info("needs", "", scene.spec.name, "friction", n.friction ? "1" : "0");
    info("needs", "", scene.spec.name, "gyroscopic", n.gyroscopic ? "1" : "0");
    info("needs", "", scene.spec.name, "speculative", n.speculative ? "1" : "0");
  }
  for (const auto& adapter : adapters) {
    info("version", adapter->engine(), "", "version", adapter->version());
    for (const BenchScene& scene : scenes) {
      for (const Preset& p : adapter->presets(scene.spec))
        info("preset", adapter->engine(), scene.spec.name, p.name, p.description);
      const std::string missing = adapter->substitutions(scene.spec);
      if (!missing.empty()) info("substitution", adapter->engine(), scene.spec.name, "", missing);
    }
  }
  info_ << std::flush;
}

}  // namespace bench
