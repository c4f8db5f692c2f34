#pragma once
// The harness's three CSV files: one row per run, one per scaling point, and the facts the
// report quotes (versions, preset descriptions, substitutions, what each scene needs).

#include <fstream>
#include <string>
#include <vector>

#include "bench_scene.h"
#include "engine_adapter.h"
#include "run.h"

namespace bench {

struct ScalingPoint {
  std::string engine;
  int bodies = 0;
  long steps = 0;  // timed steps
  double msPerStep = 0.0;
  std::string status;
  std::vector<Figure> stages;  // as in RunResult
};

class CsvOutput {
public:
  /// Opens `runsPath`, and beside it `<stem>-scaling.csv` and `<stem>-info.csv`, with a
  /// `stage_<name>_ms` column for each stage any of `adapters` times; throws
  /// std::runtime_error if a file cannot be written.
  CsvOutput(const std::string& runsPath,
            const std::vector<std::unique_ptr<EngineAdapter>>& adapters);
  void write(const RunResult& run);
  void write(const ScalingPoint& point);
  /// Everything the report needs to say about the engines and scenes of this sweep.
  void writeInfo(const std::vector<std::unique_ptr<EngineAdapter>>& adapters,
                 const std::vector<BenchScene>& scenes);

private:
  void info(const std::string& record, const std::string& engine, const std::string& scene,
            const std::string& name, const std::string& value);
  void writeStages(std::ostream& out, const std::vector<Figure>& stages) const;
  std::vector<std::string> stageColumns_;
  std::ofstream runs_, scaling_, info_;
};

}  // namespace bench
