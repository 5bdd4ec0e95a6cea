#include "sweep_command.hpp"

#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "plots.hpp"

namespace flock2::cli {
namespace {

namespace fs = std::filesystem;

std::string shortest(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// One run of the sweep.
struct Variant {
  double value;
  long long seed;
  fs::path dir;
  std::vector<std::string> args;  // argv after the program
};

// The metrics plotted against the swept value (columns of summary.csv).
const char* kPlotted[] = {"spectral_events",  "event_energy",  "low_band_energy",
                          "high_band_energy", "polarization",  "largest_cluster_fraction",
                          "subflocks",        "mean_nn_distance_m", "extent_ratio_21"};

}  // namespace

int runSweep(const SweepOptions& o) {
  // key=start:stop:step
  const std::size_t eq = o.vary.find('=');
  double start = 0, stop = 0, step = 0;
  const bool parsed = eq != std::string::npos &&
                      std::sscanf(o.vary.c_str() + eq + 1, "%lf:%lf:%lf", &start, &stop, &step) == 3;
  if (!parsed || !(step > 0) || stop < start) {
    std::fprintf(stderr, "error: --vary %s: expected key=start:stop:step with step > 0 and "
                         "start <= stop, e.g. social.fov=90:360:30\n", o.vary.c_str());
    return 2;
  }
  const std::string key = o.vary.substr(0, eq);
  std::vector<double> values;
  for (long i = 0;; ++i) {
    // Rounded to 12 significant digits: 0.05 + 2 * 0.05 is 0.15, not 0.15000000000000002.
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", start + double(i) * step);
    const double v = std::strtod(text, nullptr);
    if (v > stop + 1e-9 * std::max(1.0, std::abs(stop))) break;
    values.push_back(v);
  }
  // Check the scene at both ends of the range before anything runs.
  Scene base;
  for (double v : {values.front(), values.back()}) {
    std::vector<std::string> sets = o.sets;
    sets.push_back(key + "=" + shortest(v));
    try {
      base = loadScene(o.scene, sets);
    } catch (const SceneError& e) {
      for (const std::string& m : e.messages()) std::fprintf(stderr, "error: %s\n", m.c_str());
      return 2;
    }
  }
  const fs::path out = o.out.empty() ? fs::path("out") / (fs::path(o.scene).stem().string() + "-sweep")
                                     : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "error: %s: cannot create the sweep folder (%s)\n", out.c_str(),
                 ec.message().c_str());
    return 2;
  }
  char exe[4096];
  const ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  const std::string program = len > 0 ? std::string(exe, std::size_t(len)) : "flock2";
  const int jobs = std::max(1, o.jobs);
  const int threads = std::max(1, omp_get_num_procs() / jobs);

  std::vector<Variant> variants;
  for (double v : values) {
    for (int r = 0; r < o.repeat; ++r) {
      Variant var;
      var.value = v;
      var.seed = static_cast<long long>(base.simulation.seed) + r;
      var.dir = out / (key + "=" + shortest(v)) / ("seed-" + std::to_string(var.seed));
      var.args = {"run", o.scene};
      for (const std::string& s : o.sets) var.args.insert(var.args.end(), {"--set", s});
      var.args.insert(var.args.end(), {"--set", key + "=" + shortest(v), "--seed",
                                       std::to_string(var.seed), "--out", var.dir.string(),
                                       "--threads", std::to_string(threads), "--quiet"});
      variants.push_back(var);
    }
  }
  // jobs.txt for GNU parallel, slurm.sh for a cluster.
  {
    std::ofstream list(out / "jobs.txt");
    for (const Variant& v : variants) {
      list << "mkdir -p " << quoted(v.dir.parent_path().string()) << " && " << quoted(program);
      for (const std::string& a : v.args) list << ' ' << quoted(a);
      list << " > " << quoted((v.dir.string() + ".log")) << " 2>&1\n";
    }
    std::ofstream slurm(out / "slurm.sh");
    slurm << "#!/bin/bash\n# flock2 sweep of " << o.vary << " over " << o.scene << ": one array task per run.\n"
          << "#SBATCH --job-name=flock2-sweep\n#SBATCH --array=0-" << variants.size() - 1 << "\n"
          << "#SBATCH --cpus-per-task=" << threads << "\n"
          << "# Submit from the folder flock2 sweep ran in: sbatch " << (out / "slurm.sh").string() << "\n"
          << "mkdir -p " << quoted(out.string()) << "\n"
          << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " << quoted((out / "jobs.txt").string()) << ")\n"
          << "eval \"$line\"\n";
  }
  std::size_t done = 0;
  std::vector<const Variant*> pending;
  for (const Variant& v : variants) {
    if (fs::exists(v.dir / "summary.csv")) ++done;
    else pending.push_back(&v);
  }
  std::printf("sweep: %s over %zu values x %d seeds = %zu runs; %zu finished, %zu to run, %d at "
              "a time; job list %s/jobs.txt, Slurm array %s/slurm.sh\n",
              o.vary.c_str(), values.size(), o.repeat, variants.size(), done, pending.size(), jobs,
              out.c_str(), out.c_str());
  if (o.jobs_only) return 0;

  // Run the pending variants as child processes, `jobs` at a time.
  int failures = 0;
  std::map<pid_t, const Variant*> running;
  std::size_t next = 0, finished = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && int(running.size()) < jobs) {
      const Variant* v = pending[next++];
      fs::create_directories(v->dir.parent_path(), ec);
      std::fflush(stdout);  // or the child's copy of the buffer is printed again
      std::fflush(stderr);
      const pid_t pid = fork();
      if (pid == 0) {
        const std::string log = v->dir.string() + ".log";
        std::FILE* f = std::freopen(log.c_str(), "w", stdout);
        if (f) dup2(fileno(stdout), STDERR_FILENO);
        std::vector<char*> argv = {const_cast<char*>(program.c_str())};
        for (const std::string& a : v->args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(program.c_str(), argv.data());
        _exit(127);
      }
      running[pid] = v;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    const Variant* v = running[pid];
    running.erase(pid);
    ++finished;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok) ++failures;
    std::printf("sweep: [%zu/%zu] %s=%s seed %lld %s\n", finished, pending.size(), key.c_str(),
                shortest(v->value).c_str(), v->seed,
                ok ? "done" : ("FAILED, see " + v->dir.string() + ".log").c_str());
    std::fflush(stdout);
  }

  // Collect sweep.csv from every finished run.
  std::ofstream csv(out / "sweep.csv");
  csv << "value";
  for (const std::string& c : summaryColumns()) csv << ',' << c;
  csv << '\n';
  std::size_t rows = 0;
  for (const Variant& v : variants) {
    std::ifstream in(v.dir / "summary.csv");
    std::string header, row;
    if (!std::getline(in, header) || !std::getline(in, row)) continue;
    csv << shortest(v.value) << ',' << row << '\n';
    ++rows;
  }
  csv.close();
  // One PNG per metric against the swept value.
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo size 800,500 font ',11' noenhanced\n"
     << "set grid\n"
     << "set xlabel '" << key << "'\nset key off\n";
  for (const char* metric : kPlotted) {
    int column = 2;
    for (const std::string& c : summaryColumns()) {
      if (c == metric) break;
      ++column;
    }
    gp << "set output '" << (out / ("sweep_" + std::string(metric) + ".png")).string() << "'\n"
       << "set title '" << metric << " against " << key << " (" << o.repeat << " seed(s) per value)'\n"
       << "set ylabel '" << metric << "'\n"
       << "plot '" << (out / "sweep.csv").string() << "' every ::1 using 1:" << column
       << " with points pt 7 ps 1 lc rgb '#1f77b4', '' every ::1 using 1:" << column
       << " smooth unique with lines lc rgb '#1f77b4'\n";
  }
  runGnuplot(out / "sweep.gp", gp.str());
  std::printf("sweep: %zu of %zu runs collected in %s/sweep.csv, figures %s/sweep_*.png\n", rows,
              variants.size(), out.c_str(), out.c_str());
  return failures ? 1 : 0;
}

}  // namespace flock2::cli
