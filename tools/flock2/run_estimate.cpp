#include "run_estimate.hpp"

#include "flock2/scene/scene_schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <tuple>
#include <vector>

namespace flock2::cli {
namespace {

// One row of benchmarks/results.csv that the estimate uses.
struct BenchRow {
  std::string date, cpu, model, layout;
  int threads = 0;
  double birds = 0, bird_steps_per_s = 0;
};

// Splits one CSV line; a field in double quotes may hold commas.
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

// The rows of a `flock2 bench --csv` file; empty if it is missing or not one.
std::vector<BenchRow> readBenchmarks(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return {};
  const std::vector<std::string> header = csvFields(line);
  auto index = [&header](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : int(it - header.begin());
  };
  const int date = index("date"), cpu = index("cpu"), threads = index("threads"),
            model = index("model"), layout = index("layout"), birds = index("birds"),
            rate = index("bird_steps_per_s");
  if (std::min({date, cpu, threads, model, layout, birds, rate}) < 0) return {};
  std::vector<BenchRow> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csvFields(line);
    if (int(f.size()) != int(header.size())) continue;
    BenchRow r{f[date],
               f[cpu],
               f[model],
               f[layout],
               std::atoi(f[threads].c_str()),
               std::atof(f[birds].c_str()),
               std::atof(f[rate].c_str())};
    if (r.threads > 0 && r.birds > 0 && r.bird_steps_per_s > 0) rows.push_back(r);
  }
  return rows;
}

// The benchmark row closest to a run: same model and sparse layout (a settled murmuration's
// neighbour counts), the thread count nearest `threads`, the flock size nearest in ratio, the
// latest date among equals.
std::optional<BenchRow> closestBenchmark(const std::vector<BenchRow>& rows,
                                         const std::string& model, int threads, double birds) {
  std::optional<BenchRow> best;
  auto cost = [&](const BenchRow& r) {
    return std::make_tuple(std::abs(r.threads - threads), std::abs(std::log(r.birds / birds)));
  };
  for (const BenchRow& r : rows) {
    if (r.model != model || r.layout != "sparse") continue;
    if (!best || cost(r) < cost(*best) || (cost(r) == cost(*best) && r.date >= best->date)) {
      best = r;
    }
  }
  return best;
}

}  // namespace

std::filesystem::path defaultBenchmarks() {
  return FLOCK2_BENCHMARKS;
}

std::optional<RunEstimate> estimateRun(const Scene& scene, int threads,
                                       const std::filesystem::path& benchmarks) {
  const double birds = double(scene.birdCount());
  const auto row = closestBenchmark(readBenchmarks(benchmarks), nameOf(scene.simulation.model),
                                    threads, std::max(1.0, birds));
  if (!row) return std::nullopt;
  const double steps = std::round(scene.simulation.duration / scene.simulation.dt);
  return RunEstimate{birds * steps / row->bird_steps_per_s,
                     row->bird_steps_per_s,
                     row->birds,
                     row->threads,
                     row->cpu,
                     row->date};
}

}  // namespace flock2::cli
