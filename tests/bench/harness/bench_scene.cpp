#include "bench_scene.h"

#include "scene_catalog.h"

namespace bench {

std::vector<BenchScene> allScenes() {
  std::vector<BenchScene> scenes;
  for (const tumble::catalog::SceneEntry& entry : tumble::catalog::scenes()) {
    if (!entry.makeMeter) continue;
    const tumble::Scene scene = entry.build();
    if (!tumble::catalog::engineNeutral(scene)) continue;
    BenchScene bench;
    bench.spec = tumble::catalog::toSpec(scene, entry.needs);
    bench.quickDuration = entry.quickDuration;
    bench.answer = entry.answer;
    bench.peerTolerance = entry.peerTolerance;
    bench.makeMeter = [spec = bench.spec, make = entry.makeMeter](double dt, double duration) {
      return make(spec, dt, duration);
    };
    scenes.push_back(std::move(bench));
  }
  return scenes;
}

SceneSpec spherePile(int count) {
  return tumble::catalog::toSpec(tumble::catalog::spherePile(count));
}

SceneSpec restingSpherePile(int count) {
  return tumble::catalog::toSpec(tumble::catalog::restingSpherePile(count));
}

}  // namespace bench
