#include "bench.hpp"

#include <btBulletDynamicsCommon.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/version.hpp"

namespace flock2::cli {
namespace {

// The benchmark scene: the murmuration scene's spawn (100 x 50 x 100 m box, random headings,
// paper parameters) with `birds` birds.
Scene benchScene(int birds) {
  const std::string text = R"(
[simulation]
duration = 1000.0
settle_time = 0.0
seed = 1
[[flock]]
shape = "box"
center = [0.0, 50.0, 0.0]
size = [100.0, 50.0, 100.0]
heading_spread = 360.0
count = )" + std::to_string(birds) + "\n";
  return parseScene(text, "bench");
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

double elapsed(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int runBench(const BenchOptions& o) {
  const int threads = o.threads > 0 ? o.threads : omp_get_num_procs();
  if (o.dbvt_margin >= 0) gDbvtMargin = btScalar(o.dbvt_margin);
  const std::string cpu = cpuModel();
  std::printf("flock2 bench %s: %d settle + %d timed steps at dt 5 ms, %d threads, dbvt margin "
              "%.2f m, %s\n",
              kVersion, o.settle_steps, o.steps, threads, double(gDbvtMargin), cpu.c_str());
  std::printf("%7s %9s %9s %11s %11s %9s %10s %14s\n", "birds", "ms/step", "bullet", "neighbours",
              "perception", "flight", "other", "bird-steps/s");
  std::ofstream csv;
  if (!o.csv.empty()) {
    const bool fresh = !std::filesystem::exists(o.csv);
    csv.open(o.csv, std::ios::app);
    if (!csv) {
      std::fprintf(stderr, "error: %s: cannot write\n", o.csv.c_str());
      return 1;
    }
    if (fresh) {
      csv << "date,version,cpu,threads,dbvt_margin_m,birds,settle_steps,steps,ms_per_step,bullet_ms,"
             "neighbours_ms,perception_ms,flight_ms,other_ms,bird_steps_per_s\n";
    }
  }
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  for (int n : o.birds) {
    const Scene scene = benchScene(n);
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher(&config);
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
    auto inst = addSceneToWorld(world, scene, threads);
    const float dt = float(scene.simulation.dt);
    for (int i = 0; i < o.settle_steps; ++i) world.stepSimulation(dt, 1, dt);
    const StageTimes before = inst->flock().stageTimes();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < o.steps; ++i) world.stepSimulation(dt, 1, dt);
    const double total = elapsed(start);
    const StageTimes& after = inst->flock().stageTimes();
    const double per = 1e3 / o.steps;
    const double neighbours = per * (after.neighbours - before.neighbours);
    const double perception = per * (after.perceive - before.perceive);
    const double flight = per * (after.fly - before.fly);
    const double other = per * (after.gather - before.gather + after.wrap - before.wrap);
    const double step = per * total;
    const double bullet = step - neighbours - perception - flight - other;
    const double rate = double(n) * o.steps / total;
    std::printf("%7d %9.2f %9.2f %11.2f %11.2f %9.2f %10.2f %14.3g\n", n, step, bullet, neighbours,
                perception, flight, other, rate);
    if (csv) {
      csv << date << ',' << kVersion << ",\"" << cpu << "\"," << threads << ',' << gDbvtMargin << ','
          << n << ','
          << o.settle_steps << ',' << o.steps << ',' << step << ',' << bullet << ','
          << neighbours << ',' << perception << ',' << flight << ',' << other << ',' << rate
          << '\n';
    }
  }
  return 0;
}

}  // namespace flock2::cli
