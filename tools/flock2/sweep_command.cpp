#include "sweep_command.hpp"

#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "cli_checks.hpp"
#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "plots.hpp"
#include "run_estimate.hpp"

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
const char* kPlotted[] = {"spectral_events",  "event_energy",       "low_band_energy",
                          "high_band_energy", "polarization",       "largest_cluster_fraction",
                          "subflocks",        "mean_nn_distance_m", "extent_ratio_21"};

// A word for the job files: the program as "${FLOCK2:-/abs/path}", so a cluster can point at
// its own build; a path the double quotes would not keep literal falls back to single quotes.
std::string programWord(const std::string& program) {
  if (program.find_first_of("\"$`\\}") != std::string::npos) return quoted(program);
  return "\"${FLOCK2:-" + program + "}\"";
}

// jobs.txt (one line per run for GNU parallel, skipping a run whose summary.csv exists),
// slurm.sh (a job array over the lines, with placeholders to fill) and README.txt (how to run
// and collect).
void writeJobFiles(const fs::path& out, const std::string& program,
                   const std::vector<Variant>& variants, const std::string& vary,
                   const std::string& scene_path, const std::string& collect, const Scene& base) {
  {
    std::ofstream list(out / "jobs.txt");
    for (const Variant& v : variants) {
      // A run stopped with a checkpoint (a time limit, a signal) resumes from it.
      const std::string threads = " --threads \"${FLOCK2_THREADS:-1}\"";
      const std::string log = quoted(v.dir.string() + ".log");
      list << "[ -e " << quoted((v.dir / "summary.csv").string()) << " ] || { mkdir -p "
           << quoted(v.dir.parent_path().string()) << " && if [ -e "
           << quoted((v.dir / "checkpoint.bin").string()) << " ]; then " << programWord(program)
           << " run --resume " << quoted(v.dir.string()) << " --quiet" << threads << " >> " << log
           << " 2>&1; else " << programWord(program);
      for (const std::string& a : v.args) list << ' ' << quoted(a);
      list << threads << " > " << log << " 2>&1; fi; }\n";
    }
  }
  const auto estimate = estimateRun(base, 1, defaultBenchmarks());
  char per_run[160] = "unknown (no benchmark figures)";
  if (estimate) {
    const double t = estimate->seconds;
    std::snprintf(per_run, sizeof per_run, "about %.0f %s at 1 thread (as flock2 check estimates)",
                  t < 120 ? std::ceil(t) : std::ceil(t / 60), t < 120 ? "s" : "min");
  }
  {
    std::ofstream slurm(out / "slurm.sh");
    slurm << "#!/bin/bash\n"
          << "# flock2 sweep of " << vary << " over " << scene_path << ": one array task per run.\n"
          << "# Submit from anywhere: sbatch " << (out / "slurm.sh").string() << "\n"
          << "# Each run's flight takes " << per_run << "; set --time with a margin.\n"
          << "#SBATCH --job-name=flock2-sweep\n"
          << "#SBATCH --array=0-" << variants.size() - 1 << "\n"
          << "#SBATCH --cpus-per-task=1\n"
          << "#SBATCH --output=" << (out / "slurm-%A_%a.log").string() << "\n"
          << "# Fill in for your cluster (remove one '#' to enable):\n"
          << "##SBATCH --time=01:00:00\n"
          << "##SBATCH --mem=2G\n"
          << "##SBATCH --partition=PARTITION\n"
          << "##SBATCH --account=ACCOUNT\n"
          << "# Near the time limit (120 s before it) Slurm sends SIGTERM to this script, which\n"
          << "# passes it to flock2: it writes a checkpoint and stops (exit 130); the task is\n"
          << "# then requeued and its line resumes the run from the checkpoint.\n"
          << "#SBATCH --signal=B:TERM@120\n"
          << "#SBATCH --requeue\n"
          << "# The flock2 binary (default the one that wrote this file): export FLOCK2=...\n"
          << "export FLOCK2_THREADS=\"${SLURM_CPUS_PER_TASK:-1}\"\n"
          << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" "
          << quoted((out / "jobs.txt").string()) << ")\n"
          << "setsid bash -c \"$line\" &\n"
          << "pid=$!\n"
          << "trap 'kill -TERM -- -\"$pid\" 2>/dev/null' TERM\n"
          << "wait \"$pid\"; rc=$?\n"
          << "if [ \"$rc\" -gt 128 ]; then wait \"$pid\"; rc=$?; fi  # woken by the trap\n"
          << "if [ \"$rc\" -eq 130 ]; then scontrol requeue \"$SLURM_JOB_ID\"; fi\n"
          << "exit \"$rc\"\n"
          << "# When every task has finished, collect sweep.csv and the figures:\n"
          << "#   " << collect << "\n";
  }
  std::ofstream readme(out / "README.txt");
  readme << "flock2 sweep of " << vary << " over " << scene_path << ": " << variants.size()
         << " runs, each into <key>=<value>/seed-<seed>/ with a .log beside it.\n\n"
         << "jobs.txt has one shell command per run; a run whose summary.csv exists is skipped,\n"
         << "so any of these can be repeated after an interruption; a run stopped by SIGINT or\n"
         << "SIGTERM leaves a checkpoint and its line resumes it (flock2 run --resume DIR).\n"
         << "Paths are absolute.\n"
         << "  GNU parallel, N runs at a time on this machine:  parallel -j N < jobs.txt\n"
         << "  threads per run (default 1; results do not depend on it):  FLOCK2_THREADS=2\n"
         << "  another flock2 binary:  FLOCK2=/path/to/flock2 parallel -j N < jobs.txt\n"
         << "  Slurm: fill in the ##SBATCH placeholders in slurm.sh, then sbatch slurm.sh; a task\n"
         << "  that reaches --time is signalled 120 s before, checkpoints, is requeued and\n"
         << "  resumes (--signal=B:TERM@120, --requeue)\n\n"
         << "Each run's flight takes " << per_run << ".\n"
         << "When all have finished, collect sweep.csv and sweep_<metric>.png (it runs nothing\n"
         << "that is finished):\n  " << collect << "\n";
}

}  // namespace

int runSweep(const SweepOptions& o) {
  if (sceneTakenBySet("sweep", o.scene, o.sets)) return 2;
  // key=start:stop:step
  const std::size_t eq = o.vary.find('=');
  double start = 0, stop = 0, step = 0;
  const bool parsed = eq != std::string::npos && std::sscanf(o.vary.c_str() + eq + 1, "%lf:%lf:%lf",
                                                             &start, &stop, &step) == 3;
  if (!parsed || !(step > 0) || stop < start) {
    std::fprintf(stderr,
                 "error: --vary %s: expected key=start:stop:step with step > 0 and "
                 "start <= stop, e.g. social.fov=90:360:30\n",
                 o.vary.c_str());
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
  const fs::path out_given = o.out.empty()
                                 ? fs::path("out") / (fs::path(o.scene).stem().string() + "-sweep")
                                 : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(out_given, ec);
  if (ec) {
    std::fprintf(stderr, "error: %s: cannot create the sweep folder (%s)\n", out_given.c_str(),
                 ec.message().c_str());
    return 2;
  }
  // Absolute paths, so the job files run from any working folder (a cluster node's).
  const fs::path out = fs::absolute(out_given).lexically_normal();
  const std::string scene_path = fs::absolute(o.scene).lexically_normal().string();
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
      var.args = {"run", scene_path};
      for (const std::string& s : o.sets) var.args.insert(var.args.end(), {"--set", s});
      var.args.insert(var.args.end(),
                      {"--set", key + "=" + shortest(v), "--seed", std::to_string(var.seed),
                       "--out", var.dir.string(), "--quiet"});
      variants.push_back(var);
    }
  }
  // The command that collects sweep.csv once the jobs have run (it runs nothing finished).
  std::string collect = quoted(program) + " sweep " + quoted(scene_path) + " --vary " +
                        quoted(o.vary) + " --repeat " + std::to_string(o.repeat) + " --out " +
                        quoted(out.string());
  if (!o.sets.empty()) {
    collect += " --set";
    for (const std::string& set : o.sets) collect += " " + quoted(set);
  }
  // A folder holds one sweep: its finished runs are reused by their summary.csv alone, so a
  // sweep with another scene, key or --set must not resume into it.
  {
    std::string definition = "scene " + scene_path + "\nvary " + o.vary + "\n";
    for (const std::string& set : o.sets) definition += "set " + set + "\n";
    const fs::path file = out / "sweep-definition.txt";
    if (fs::exists(file)) {
      std::ifstream in(file);
      const std::string held((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      if (held != definition) {
        std::fprintf(stderr,
                     "error: %s holds another sweep, whose runs this one would reuse as its own:\n"
                     "%sthis one is\n%sgive another --out, or delete the folder to start again\n",
                     out.c_str(), held.c_str(), definition.c_str());
        return 2;
      }
    } else {
      std::ofstream(file) << definition;
    }
  }
  writeJobFiles(out, program, variants, o.vary, scene_path, collect, base);
  std::size_t done = 0;
  std::vector<const Variant*> pending;
  for (const Variant& v : variants) {
    if (fs::exists(v.dir / "summary.csv"))
      ++done;
    else
      pending.push_back(&v);
  }
  std::printf(
      "sweep: %s over %zu values x %d seeds = %zu runs; %zu finished, %zu to run, %d at "
      "a time; job list %s/jobs.txt, Slurm array %s/slurm.sh\n",
      o.vary.c_str(), values.size(), o.repeat, variants.size(), done, pending.size(), jobs,
      out.c_str(), out.c_str());
  if (o.jobs_only) {
    std::printf(
        "sweep: run them with `parallel -j N < %s/jobs.txt` (FLOCK2_THREADS=k threads "
        "each, default 1) or `sbatch %s/slurm.sh`; then collect sweep.csv with: %s\n",
        out.c_str(), out.c_str(), collect.c_str());
    return 0;
  }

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
        std::vector<std::string> args = v->args;
        if (fs::exists(v->dir / "checkpoint.bin"))  // stopped earlier: continue it
          args = {"run", "--resume", v->dir.string(), "--quiet"};
        args.insert(args.end(), {"--threads", std::to_string(threads)});
        std::vector<char*> argv = {const_cast<char*>(program.c_str())};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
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
  std::vector<bool> measured(summaryColumns().size(), false);  // some run has a value, not NA
  for (const Variant& v : variants) {
    std::ifstream in(v.dir / "summary.csv");
    std::string header, row;
    if (!std::getline(in, header) || !std::getline(in, row)) continue;
    csv << shortest(v.value) << ',' << row << '\n';
    std::stringstream fields(row);
    std::size_t k = 0;
    for (std::string f; std::getline(fields, f, ',') && k < measured.size(); ++k) {
      if (f != "NA") measured[k] = true;
    }
    ++rows;
  }
  csv.close();
  // One PNG per metric against the swept value.
  std::ostringstream gp;
  gp << "set datafile separator ','\nset datafile missing 'NA'\n"
     << "set terminal pngcairo size 800,500 font ',11' noenhanced\n"
     << "set grid\n"
     << "set xlabel '" << key << "'\nset key off\n";
  std::string unplotted;
  for (const char* metric : kPlotted) {
    const auto& names = summaryColumns();
    const std::size_t k =
        std::size_t(std::find(names.begin(), names.end(), metric) - names.begin());
    const int column = int(k) + 2;  // after the value
    if (!measured[k]) {             // an analysis these runs did not do: no figure of NA
      unplotted += (unplotted.empty() ? "" : ", ") + std::string(metric);
      continue;
    }
    gp << "set output '" << (out / ("sweep_" + std::string(metric) + ".png")).string() << "'\n"
       << "set title '" << metric << " against " << key << " (" << o.repeat
       << " seed(s) per value)'\n"
       << "set ylabel '" << metric << "'\n"
       << "plot '" << (out / "sweep.csv").string() << "' every ::1 using 1:" << column
       << " with points pt 7 ps 1 lc rgb '#1f77b4', '' every ::1 using 1:" << column
       << " smooth unique with lines lc rgb '#1f77b4'\n";
  }
  runGnuplot(out / "sweep.gp", gp.str());
  std::printf("sweep: %zu of %zu runs collected in %s/sweep.csv, figures %s/sweep_*.png\n", rows,
              variants.size(), out.c_str(), out.c_str());
  if (!unplotted.empty()) {
    std::printf(
        "sweep: not measured by these runs, so not drawn: %s (output.spectrum = true "
        "measures the spectral ones)\n",
        unplotted.c_str());
  }
  return failures ? 1 : 0;
}

}  // namespace flock2::cli
