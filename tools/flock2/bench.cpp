#include "bench.hpp"

#include <btBulletDynamicsCommon.h>
#include <omp.h>

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flock2/bullet/parallel_world.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/scene/scene_world.hpp"
#include "flock2/version.hpp"

namespace flock2::cli {
namespace {

// Spawn densities [birds/m^3] of the two layouts: sparse sees about 19 birds within R = 10 m
// in its field of view, dense about 150 (a settled murmuration's "100+"; docs/design.md,
// "Acceptance targets").
double layoutDensity(const std::string& layout) {
  return layout == "dense" ? 0.04 : 0.005;
}

// The benchmark scene: paper parameters, `birds` birds uniform in a box of the layout's density
// (at most 130 m tall), level with random headings.
Scene benchScene(int birds, const std::string& layout, const std::string& model) {
  const double volume = birds / layoutDensity(layout);
  const double height = std::min(130.0, std::cbrt(volume));
  const double side = std::sqrt(volume / height);
  const std::string text = R"(
[simulation]
duration = 1000.0
settle_time = 0.0
seed = 1
model = ")" + model + R"("
[world]
min = [-150.0, 0.0, -150.0]
max = [150.0, 150.0, 150.0]
[[flock]]
shape = "box"
center = [0.0, 75.0, 0.0]
heading_spread = 360.0
size = [)" + std::to_string(side) +
                           ", " + std::to_string(height) + ", " + std::to_string(side) +
                           "]\ncount = " + std::to_string(birds) + "\n";
  return parseScene(text, "bench");
}

// Bytes Bullet holds: every Bullet allocation (bodies, proxies, tree nodes, pair caches, solver
// pools) goes through btAlignedAlloc, which the bench routes here to count them.
std::atomic<long long> g_bullet_bytes{0};

void* countedAlloc(size_t size) {
  void* p = std::malloc(size);
  if (p != nullptr) g_bullet_bytes += (long long)malloc_usable_size(p);
  return p;
}

void countedFree(void* p) {
  if (p == nullptr) return;
  g_bullet_bytes -= (long long)malloc_usable_size(p);
  std::free(p);
}

// Heap bytes in use outside Bullet: everything malloc holds minus what Bullet allocated.
long long heapOutsideBullet() {
  const struct mallinfo2 m = mallinfo2();
  return (long long)(m.uordblks + m.hblkhd) - g_bullet_bytes.load();
}

// Peak resident memory of the process so far [MB].
double peakMegabytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

// Wall time per Bullet BT_PROFILE zone, through Bullet's custom zone hooks (docs/design.md,
// "Measured facts about Bullet 3.24"):
// zones nest, so each keeps its start on a stack; only the bench installs these.
struct ZoneTimes {
  std::vector<std::pair<const char*, std::chrono::steady_clock::time_point>> open;
  std::vector<std::pair<std::string, double>> total;  // zone name, seconds (first-seen order)
};
ZoneTimes g_zones;

void enterZone(const char* name) {
  g_zones.open.emplace_back(name, std::chrono::steady_clock::now());
}

void leaveZone() {
  if (g_zones.open.empty()) return;
  const auto [name, start] = g_zones.open.back();
  g_zones.open.pop_back();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Indented by depth.
  const std::string label = std::string(2 * g_zones.open.size(), ' ') + name;
  for (auto& [zone, t] : g_zones.total) {
    if (zone == label) {
      t += s;
      return;
    }
  }
  g_zones.total.emplace_back(label, s);
}

double elapsed(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The reference row: copies of the flock's bodies (shape, mass, inertia, damping, transform,
// velocities, filter) in a stock btDiscreteDynamicsWorld with Bullet's own serial stages and
// world gravity, each held up by a constant lift of m g, so they fly straight on at their
// speed. Returns the wall time per step [ms] of `steps` steps after 20 unmeasured ones, with
// the forces applied before each step (as a user of a plain world would) inside the time.
// With `threads` > 0 the copies fly in a ParallelDynamicsWorld instead (what it alone buys),
// with its free-body path on or off as `bypass` says.
double referenceStep(btDiscreteDynamicsWorld& flock_world, float dt, int steps, int threads = 0,
                     bool bypass = true) {
  constexpr btScalar kGravity = 9.81f;  // [m/s^2]
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> owned;
  if (threads > 0) {
    auto parallel = std::make_unique<ParallelDynamicsWorld>(&dispatcher, &broadphase, &solver,
                                                            &config, threads);
    parallel->setBypassEnabled(bypass);
    owned = std::move(parallel);
  } else {
    owned = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, &solver, &config);
  }
  btDiscreteDynamicsWorld& world = *owned;
  world.setGravity(btVector3(0, -kGravity, 0));
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<btVector3> lift;
  for (int i = 0; i < flock_world.getNumCollisionObjects(); ++i) {
    const btRigidBody* b = btRigidBody::upcast(flock_world.getCollisionObjectArray()[i]);
    if (b == nullptr || b->isStaticOrKinematicObject()) continue;
    const btScalar mass = btScalar(1) / b->getInvMass();
    btRigidBody::btRigidBodyConstructionInfo info(
        mass, nullptr, const_cast<btCollisionShape*>(b->getCollisionShape()), b->getLocalInertia());
    info.m_startWorldTransform = b->getWorldTransform();
    info.m_linearDamping = b->getLinearDamping();
    info.m_angularDamping = b->getAngularDamping();
    auto copy = std::make_unique<btRigidBody>(info);
    copy->setLinearVelocity(b->getLinearVelocity());
    copy->setAngularVelocity(b->getAngularVelocity());
    copy->setActivationState(DISABLE_DEACTIVATION);
    const btBroadphaseProxy* proxy = b->getBroadphaseHandle();
    world.addRigidBody(copy.get(), proxy->m_collisionFilterGroup, proxy->m_collisionFilterMask);
    lift.emplace_back(0, mass * kGravity, 0);
    bodies.push_back(std::move(copy));
  }
  const auto step = [&] {
    for (std::size_t i = 0; i < bodies.size(); ++i) bodies[i]->applyCentralForce(lift[i]);
    world.stepSimulation(dt, 1, dt);
  };
  for (int i = 0; i < 20; ++i) step();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) step();
  const double ms = 1e3 * elapsed(start) / steps;
  for (auto& b : bodies) world.removeRigidBody(b.get());
  return ms;
}

}  // namespace

int runBench(const BenchOptions& o) {
  btAlignedAllocSetCustom(countedAlloc, countedFree);
  const int threads = o.threads > 0 ? o.threads : omp_get_num_procs();
  gDbvtMargin = btScalar(o.dbvt_margin);
  const std::string cpu = cpuModel();
  std::printf(
      "flock2 bench %s: %d settle + %d timed steps at dt 5 ms, %d threads, dbvt margin "
      "%.2f m, %s\n",
      kVersion, o.settle_steps, o.steps, threads, double(gDbvtMargin), cpu.c_str());
  std::printf("%8s %7s %7s %9s %9s %11s %11s %9s %8s %13s %9s %9s\n", "model", "layout", "birds",
              "ms/step", "bullet", "neighbours", "perception", "flight", "other", "bird-steps/s",
              "peak MB", "B/bird");
  std::ofstream csv;
  if (!o.csv.empty()) {
    const bool fresh = !std::filesystem::exists(o.csv);
    csv.open(o.csv, std::ios::app);
    if (!csv) {
      std::fprintf(stderr, "error: %s: cannot write\n", o.csv.c_str());
      return 1;
    }
    if (fresh) {
      csv << "date,version,cpu,threads,dbvt_margin_m,model,layout,birds,settle_steps,steps,"
             "ms_per_step,bullet_ms,neighbours_ms,perception_ms,flight_ms,other_ms,"
             "bird_steps_per_s,peak_rss_mb,heap_outside_bullet_bytes_per_bird\n";
    }
  }
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  for (const std::string& model : o.models)
    for (const std::string& layout : o.layouts)
      for (int n : o.birds) {
        const Scene scene = benchScene(n, layout, model);
        const long long heap_before = heapOutsideBullet();
        btDefaultCollisionConfiguration config;
        btCollisionDispatcher dispatcher(&config);
        btDbvtBroadphase broadphase;
        btSequentialImpulseConstraintSolver solver;
        ParallelDynamicsWorld world(&dispatcher, &broadphase, &solver, &config, threads);
        world.setBypassEnabled(o.bypass);
        auto inst = addSceneToWorld(world, scene, threads);
        const float dt = float(scene.simulation.dt);
        for (int i = 0; i < o.settle_steps; ++i) world.stepSimulation(dt, 1, dt);
        btEnterProfileZoneFunc* const bullet_enter = btGetCurrentEnterProfileZoneFunc();
        btLeaveProfileZoneFunc* const bullet_leave = btGetCurrentLeaveProfileZoneFunc();
        if (o.bullet_zones) {
          g_zones = ZoneTimes{};
          btSetCustomEnterProfileZoneFunc(enterZone);
          btSetCustomLeaveProfileZoneFunc(leaveZone);
        }
        const StageTimes before = inst->flock().stageTimes();
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < o.steps; ++i) world.stepSimulation(dt, 1, dt);
        const double total = elapsed(start);
        if (o.bullet_zones) {
          btSetCustomEnterProfileZoneFunc(bullet_enter);
          btSetCustomLeaveProfileZoneFunc(bullet_leave);
        }
        const StageTimes& after = inst->flock().stageTimes();
        const double per = 1e3 / o.steps;
        const double neighbours = per * (after.neighbours - before.neighbours);
        const double perception = per * (after.perceive - before.perceive);
        const double flight = per * (after.fly - before.fly);
        const double other = per * (after.gather - before.gather + after.wrap - before.wrap);
        const double step = per * total;
        const double bullet = step - neighbours - perception - flight - other;
        const double rate = double(n) * o.steps / total;
        const double peak = peakMegabytes();
        // The flock's, the search's and the perception's arrays, grown in set-up and settling.
        const double per_bird = double(heapOutsideBullet() - heap_before) / n;
        std::printf("%8s %7s %7d %9.2f %9.2f %11.2f %11.2f %9.2f %8.2f %13.3g %9.0f %9.0f\n",
                    model.c_str(), layout.c_str(), n, step, bullet, neighbours, perception, flight,
                    other, rate, peak, per_bird);
        if (o.bullet_zones) {
          std::printf(
              "    Bullet zones, ms per step (the flock's pre-tick work is inside "
              "internalSingleStepSimulation, not in a zone):\n");
          for (const auto& [zone, t] : g_zones.total) {
            std::printf("      %-40s %8.3f\n", zone.c_str(), 1e3 * t / o.steps);
          }
        }
        // The same bodies in a stock Bullet world, and in a ParallelDynamicsWorld without the
        // flock, timed now so the machine's drift cancels.
        const double stock = o.reference ? referenceStep(world, dt, o.steps) : 0.0;
        const double alone =
            o.reference ? referenceStep(world, dt, o.steps, threads, o.bypass) : 0.0;
        const auto reference_row = [&](const char* name, const char* csv_name, double ms,
                                       const char* ratio, double value) {
          std::printf("%8s %7s %7d %9.2f %9.2f %11s %11s %9s %8s %13.3g   %s = %.2f\n", name,
                      layout.c_str(), n, ms, ms, "-", "-", "-", "-", 1e3 * n / ms, ratio, value);
          if (!csv) return;
          csv << date << ',' << kVersion << ",\"" << cpu << "\"," << threads << ',' << gDbvtMargin
              << ',' << csv_name << ',' << layout << ',' << n << ',' << o.settle_steps << ','
              << o.steps << ',' << ms << ',' << ms << ",0,0,0,0," << 1e3 * n / ms << ','
              << peakMegabytes() << ",0\n";
        };
        if (csv) {
          csv << date << ',' << kVersion << ",\"" << cpu << "\"," << threads << ',' << gDbvtMargin
              << ',' << model << ',' << layout << ',' << n << ',' << o.settle_steps << ','
              << o.steps << ',' << step << ',' << bullet << ',' << neighbours << ',' << perception
              << ',' << flight << ',' << other << ',' << rate << ',' << peak << ',' << per_bird
              << '\n';
        }
        if (o.reference) {
          reference_row("stock", "stock-bullet", stock, "flock / stock", step / stock);
          reference_row("parallel", "parallel-world", alone, "parallel / stock", alone / stock);
        }
        std::fflush(stdout);
      }
  return 0;
}

}  // namespace flock2::cli
