#include "check_command.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_checks.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_schema.hpp"
#include "run_command.hpp"
#include "run_estimate.hpp"
#include "run_outputs.hpp"

namespace flock2::cli {
namespace {

std::string withCommas(double v) {
  std::string digits = std::to_string(std::llround(v)), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

int runCheck(const CheckOptions& o) {
  if (sceneTakenBySet("check", o.scene, o.sets)) return 2;
  std::vector<std::string> sets = o.sets;
  if (o.seed >= 0) sets.push_back("simulation.seed=" + std::to_string(o.seed));
  Scene scene;
  try {
    scene = loadScene(o.scene, sets);
  } catch (const SceneError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "error: %s\n", m.c_str());
    std::fprintf(stderr, "check: %s is not valid (%zu problem%s)\n", o.scene.c_str(),
                 e.messages().size(), e.messages().size() == 1 ? "" : "s");
    return 2;
  }
  printSceneWarnings(scene);
  if (!o.quiet) std::printf("%s\n", resolvedSceneToml(scene).c_str());

  const std::filesystem::path out =
      o.out.empty() ? std::filesystem::path("out") / std::filesystem::path(o.scene).stem()
                    : std::filesystem::path(o.out);
  const double dt = scene.simulation.dt;
  const long steps = std::lround(scene.simulation.duration / dt);
  const double birds = double(scene.birdCount());
  std::printf("check: %s is valid: %s birds, %.6g s at dt %.6g s = %s steps, model %s%s\n",
              o.scene.c_str(), withCommas(birds).c_str(), scene.simulation.duration, dt,
              withCommas(double(steps)).c_str(), nameOf(scene.simulation.model),
              scene.warnings.empty() ? "" : " (see the warnings above)");

  // The files, with the size of the one that can grow large.
  std::string files;
  for (const std::string& f : runOutputFiles(scene, false))
    files += (files.empty() ? "" : ", ") + f;
  std::printf("writes: %s/{%s}\n", out.string().c_str(), files.c_str());
  if (scene.output.trajectory_every > 0) {
    // Bytes per bird and frame: CSV about 190 (13 numbers), measured on 5,000-bird
    // trajectories; H5MD (13 doubles, shuffled and deflated) 61, measured at 10,000 birds (README,
    // "Trajectories in HDF5").
    const bool h5md = scene.output.trajectory_format == TrajectoryFormat::kH5md;
    const double per_bird = h5md ? 61.0 : 190.0;
    const double rows = std::floor(double(steps) / double(scene.output.trajectory_every)) + 1;
    std::printf("%s: about %.0f MB (%s frames of %s birds)\n",
                h5md ? "trajectory.h5" : "trajectory.csv", 1e-6 * per_bird * rows * birds,
                withCommas(rows).c_str(), withCommas(birds).c_str());
  }
  if (scene.output.render) {
    const double frames = std::floor(scene.simulation.duration * scene.render.fps) + 1;
    std::printf("frames: %s PNGs at %lldx%lld\n", withCommas(frames).c_str(),
                static_cast<long long>(scene.render.width),
                static_cast<long long>(scene.render.height));
  }

  // Wall time from the benchmark figures of this repository.
  const int threads = o.threads > 0 ? o.threads : omp_get_num_procs();
  const std::filesystem::path bench_csv =
      o.benchmarks.empty() ? defaultBenchmarks() : std::filesystem::path(o.benchmarks);
  if (const auto e = estimateRun(scene, threads, bench_csv)) {
    std::printf(
        "estimate: about %.0f s (%.1f min) of flight at %d thread%s, from %s bird-steps/s "
        "measured at %s birds, %d thread%s on %s (%s, %s); rendering%s comes on top\n",
        e->seconds, e->seconds / 60, threads, threads == 1 ? "" : "s",
        withCommas(e->bird_steps_per_s).c_str(), withCommas(e->birds).c_str(), e->threads,
        e->threads == 1 ? "" : "s", e->cpu.c_str(), e->date.c_str(), bench_csv.string().c_str(),
        scene.output.observables || scene.output.spectrum ? " and the analyses" : "");
  } else {
    std::printf("estimate: none (no %s rows in %s; flock2 bench --csv FILE writes them)\n",
                nameOf(scene.simulation.model), bench_csv.string().c_str());
  }
  std::printf("run it: flock2 run %s%s; a still of the spawn: flock2 check %s --frame 0\n",
              o.scene.c_str(), o.sets.empty() ? "" : " --set ...", o.scene.c_str());

  if (o.frame >= 0) {  // a still of the spawn, through flock2 render
    if (o.frame != 0) {
      std::fprintf(stderr,
                   "error: --frame %g: check renders the spawn only (--frame 0); "
                   "flock2 render SCENE --frame T renders time T\n",
                   o.frame);
      return 2;
    }
    RunCommandOptions render;
    render.scene = o.scene;
    render.sets = o.sets;
    render.seed = o.seed;
    render.out = (out.string() + "-spawn");
    render.threads = o.threads;
    render.quiet = true;
    render.render = true;
    render.frame = 0;
    return runCommand(render);
  }
  return 0;
}

}  // namespace flock2::cli
