// flock2: the command-line front end. Subcommands grow with the project; `demo` flies a few
// birds through scripted turns.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

#include "analyze_command.hpp"
#include "bench.hpp"
#include "check_command.hpp"
#include "cli_checks.hpp"
#include "demo.hpp"
#include "energy_command.hpp"
#include "flock2/scene/scene_schema.hpp"
#include "flock2/version.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"
#include "waves_command.hpp"

namespace {

// OpenMP threads that wait by spinning collapse when another process shares the cores (a
// 1,000-bird run beside a 2-thread run: 3.3x slower with libgomp's default spin, 1.6x with a
// passive wait; README, Performance). libgomp reads OMP_WAIT_POLICY once, as it loads, so
// unless the user chose a policy the command sets a passive one and starts itself again.
void preferPassiveWait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: go on with libgomp's default
}

}  // namespace

int main(int argc, char** argv) {
  preferPassiveWait(argv);
  CLI::App app{"flock2: the Flock2 orientation-based flocking model (Hoetzlein 2024) on Bullet"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("flock2 ") + flock2::kVersion + " (commit " +
                                        flock2::commitId() + ")");

  flock2::cli::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand("demo",
                                          "Fly a few birds through scripted turns and "
                                          "print speed, height, bank and power");
  demo_cmd->add_option("--duration", demo.duration, "Simulated time [s]")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  demo_cmd->add_option("--dt", demo.dt, "Substep length [s]")
      ->check(CLI::Range(1e-4, 0.05))
      ->capture_default_str();
  demo_cmd->add_option("--every", demo.every, "Table row interval [s]")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();

  // The options flock2 run and flock2 render share, declared once.
  auto addRunOptions = [](CLI::App* cmd, flock2::cli::RunCommandOptions& o) {
    cmd->add_option("scene", o.scene, "Scene file (TOML)");
    cmd->add_option("--set", o.sets,
                    "Override a scene key, e.g. --set social.boundary=0 --set flock.0.count=500")
        ->take_all();
    cmd->add_option("--seed", o.seed, "Random seed (overrides [simulation] seed)")
        ->check(flock2::cli::nonNegativeNumber());
    cmd->add_option("--out", o.out, "Output folder (default out/<scene name>)");
    cmd->add_option("--threads", o.threads,
                    "Threads (default: all cores); outputs do not depend on it")
        ->check(flock2::cli::threadCount());
    cmd->add_flag("--quiet", o.quiet, "No progress line");
    cmd->add_option("--dbvt-margin", o.dbvt_margin,
                    "Bullet's gDbvtMargin [m]; results do not depend on it")
        ->check(flock2::cli::nonNegativeNumber())
        ->capture_default_str();
  };

  flock2::cli::RunCommandOptions run;
  CLI::App* run_cmd = app.add_subcommand("run",
                                         "Run a scene headless and write its time series, "
                                         "final state and resolved scene");
  addRunOptions(run_cmd, run);
  run_cmd->add_option("--resume", run.resume,
                      "Continue the run in this folder from its latest checkpoint (checkpoint.bin) "
                      "and append to its outputs; give no scene, --set, --seed or --out");
  run_cmd
      ->add_option("--until", run.until,
                   "Stop at this simulated time [s] with a checkpoint (continue with --resume)")
      ->check(flock2::cli::positiveNumber());

  flock2::cli::BenchOptions bench;
  flock2::cli::RunCommandOptions render;
  render.render = true;
  CLI::App* render_cmd = app.add_subcommand(
      "render",
      "Run a scene and render it off-screen (OSMesa): numbered PNG frames and an MP4 "
      "(with ffmpeg), or one still with --frame");
  addRunOptions(render_cmd, render);
  render_cmd
      ->add_option("--fps", render.fps, "Frames per simulated second (default [render] fps, 25)")
      ->check(flock2::cli::positiveNumber());
  render_cmd->add_option("--size", render.size,
                         "Image size WIDTHxHEIGHT (default [render], 1280x720)");
  render_cmd
      ->add_option("--frame", render.frame,
                   "Run to this time [s] and write one still.png instead (0: the spawn)")
      ->check(flock2::cli::nonNegativeNumber());
  render_cmd->add_option("--camera", render.camera,
                         "fixed, orbit or follow (default [render] camera)");
  render_cmd->add_option("--colour", render.colour,
                         "plain, boundary, acceleration, reacting or bank "
                         "(default [render] colour)");
  render_cmd->add_option("--look", render.look, "mesh or dart (default [render] look)");

  CLI::App* bench_cmd = app.add_subcommand("bench",
                                           "Time fixed scenes: ms per step by stage and "
                                           "bird-steps per second");
  bench_cmd->add_option("--birds", bench.birds, "Flock sizes")->capture_default_str();
  bench_cmd->add_option("--settle-steps", bench.settle_steps, "Steps before timing")
      ->check(flock2::cli::nonNegativeNumber())
      ->capture_default_str();
  bench_cmd->add_option("--steps", bench.steps, "Timed steps")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  bench_cmd->add_option("--threads", bench.threads, "Threads (default: all cores)")
      ->check(flock2::cli::threadCount());
  bench_cmd->add_option("--csv", bench.csv, "Append the results to this CSV file");
  bench_cmd
      ->add_option("--dbvt-margin", bench.dbvt_margin,
                   "Bullet's gDbvtMargin [m] (Bullet's own is 0.05)")
      ->check(flock2::cli::nonNegativeNumber())
      ->capture_default_str();
  bench_cmd
      ->add_option("--layouts", bench.layouts,
                   "sparse (~19 birds in view within 10 m) "
                   "and/or dense (~150)")
      ->check(CLI::IsMember({"sparse", "dense"}))
      ->capture_default_str();
  bench_cmd->add_flag("--bullet-zones", bench.bullet_zones,
                      "Also print Bullet's own stages (its BT_PROFILE zones), ms per step");
  bench_cmd->add_flag("!--no-reference", bench.reference,
                      "Skip the two reference rows (the same bodies flying straight under "
                      "constant forces, without the flock, in a stock btDiscreteDynamicsWorld "
                      "and in ParallelDynamicsWorld)");
  bench_cmd->add_flag(
      "!--no-bypass", bench.bypass,
      "Run Bullet's own islands, solver and AABB update for every body (to "
      "measure what ParallelDynamicsWorld's free-body path saves; the parallel reference row "
      "too)");
  bench_cmd->add_option("--models", bench.models, "flock2 and/or reynolds")
      ->check(CLI::IsMember({"flock2", "reynolds"}))
      ->capture_default_str();

  flock2::cli::EnergyOptions energy;
  CLI::App* energy_cmd =
      app.add_subcommand("energy",
                         "Regenerate the paper's Table 1 and Figs. 5-6: Flock2 (torque), Flock2 "
                         "(kinematic comparison mode) and Reynolds, 10,000 birds each");
  energy_cmd->add_option("--scenes", energy.scenes, "Folder with energy-*.toml")
      ->capture_default_str();
  energy_cmd->add_option("--out", energy.out, "Output folder")->capture_default_str();
  energy_cmd->add_option("--set", energy.sets, "Override a key in all three scenes")->take_all();
  energy_cmd->add_option("--threads", energy.threads, "Threads (default: all cores)")
      ->check(flock2::cli::threadCount());
  energy_cmd->add_flag("--quiet", energy.quiet, "No progress lines");

  flock2::cli::WavesOptions waves;
  CLI::App* waves_cmd = app.add_subcommand(
      "waves",
      "Regenerate the paper's Fig. 8 pair: frequency analysis of Flock2 and Reynolds, "
      "10,000 birds, 40 s");
  waves_cmd->add_option("--scenes", waves.scenes, "Folder with waves-*.toml")
      ->capture_default_str();
  waves_cmd->add_option("--out", waves.out, "Output folder")->capture_default_str();
  waves_cmd->add_option("--set", waves.sets, "Override a key in both scenes")->take_all();
  waves_cmd->add_option("--threads", waves.threads, "Threads (default: all cores)")
      ->check(flock2::cli::threadCount());
  waves_cmd->add_flag("--quiet", waves.quiet, "No progress lines");

  flock2::cli::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep",
      "Run a scene over a range of one key, each variant its own process (resumable); "
      "collect sweep.csv and a figure per metric");
  sweep_cmd->add_option("scene", sweep.scene, "Scene file (TOML)");
  sweep_cmd->add_option("--vary", sweep.vary, "key=start:stop:step, e.g. social.fov=90:360:30")
      ->required();
  sweep_cmd->add_option("--repeat", sweep.repeat, "Seeds per value")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  sweep_cmd->add_option("--jobs", sweep.jobs, "Runs at once")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep.out, "Sweep folder (default out/<scene name>-sweep)");
  sweep_cmd->add_option("--set", sweep.sets, "Override a key in every variant")->take_all();
  sweep_cmd->add_flag("--jobs-only", sweep.jobs_only,
                      "Only write jobs.txt (GNU parallel) and slurm.sh (Slurm array)");

  flock2::cli::CheckOptions check;
  CLI::App* check_cmd = app.add_subcommand(
      "check",
      "Validate a scene without running it: the resolved scene, the files a run writes and an "
      "estimate of its wall time from the benchmark figures");
  check_cmd->add_option("scene", check.scene, "Scene file (TOML)");
  check_cmd->add_option("--set", check.sets, "Override a scene key, as for flock2 run")->take_all();
  check_cmd->add_option("--seed", check.seed, "Random seed (overrides [simulation] seed)")
      ->check(flock2::cli::nonNegativeNumber());
  check_cmd->add_option("--out", check.out, "The output folder a run would use");
  check_cmd
      ->add_option("--threads", check.threads, "Threads the estimate is for (default: all cores)")
      ->check(flock2::cli::threadCount());
  check_cmd->add_flag("--quiet", check.quiet, "Only the summary lines, not the resolved scene");
  check_cmd
      ->add_option("--frame", check.frame,
                   "0: also render a still of the spawn into OUT-spawn/still.png")
      ->check(flock2::cli::nonNegativeNumber());
  check_cmd->add_option("--benchmarks", check.benchmarks,
                        "Benchmark CSV for the estimate (default the repository's "
                        "benchmarks/results.csv)");

  flock2::cli::AnalyzeOptions analyze;
  CLI::App* analyze_cmd = app.add_subcommand(
      "analyze",
      "Field observables of a run (spacing, shape, order, correlations, turn propagation, "
      "kymograph) from its trajectory.h5 or trajectory.csv, beside measurements of real "
      "starling flocks");
  analyze_cmd->add_option("run", analyze.run_dir, "A folder flock2 run wrote")->required();
  analyze_cmd->add_option("--out", analyze.out, "Output folder (default RUN/analysis)");
  analyze_cmd->add_option("--at", analyze.at, "Snapshot times [s] (default: every --every s)")
      ->take_all();
  analyze_cmd->add_option("--every", analyze.every, "Snapshot interval [s]")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  analyze_cmd->add_option("--from", analyze.from, "Window start [s] (default the settle time)")
      ->check(flock2::cli::nonNegativeNumber());
  analyze_cmd->add_option("--to", analyze.to, "Window end [s] (default the run's end)")
      ->check(flock2::cli::nonNegativeNumber());
  analyze_cmd->add_option("--turn", analyze.turn,
                          "Turn window START:END [s] (default: where the flock turns most)");
  analyze_cmd
      ->add_option("--turn-length", analyze.turn_length,
                   "Length of the turn window searched for [s]")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  analyze_cmd
      ->add_option("--min-turn", analyze.min_turn,
                   "A turn of the flock's mean velocity smaller than this is not judged "
                   "[deg]")
      ->check(flock2::cli::nonNegativeNumber())
      ->capture_default_str();
  analyze_cmd
      ->add_option("--event-min", analyze.event_min,
                   "Splits and merges count parts of at least this many birds")
      ->check(flock2::cli::positiveNumber())
      ->capture_default_str();
  analyze_cmd->add_option("--bins", analyze.bins, "Kymograph bins along its axis")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  analyze_cmd
      ->add_option("--kymograph-axis", analyze.kymograph_axis,
                   "Bin the kymograph along the flock's long axis, or along its mean velocity "
                   "(+axis the direction of flight: a wave against the flight has a negative "
                   "speed)")
      ->check(CLI::IsMember({"long", "velocity"}))
      ->capture_default_str();
  analyze_cmd->add_flag("--quiet", analyze.quiet, "No progress line");

  CLI::App* reference_cmd = app.add_subcommand(
      "reference",
      "Print the scene reference (every table and key with unit, default, allowed values and "
      "meaning) as Markdown; the README's scene reference is this output");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Unknown flags, missing values, bad numbers: one line naming the problem, exit code 2.
    std::fprintf(stderr, "error: %s (see flock2 --help)\n", e.what());
    return 2;
  }
  if (*reference_cmd) {
    std::fputs(flock2::sceneReferenceMarkdown().c_str(), stdout);
    return 0;
  }
  if (*analyze_cmd) return flock2::cli::runAnalyze(analyze);
  if (*check_cmd) return flock2::cli::runCheck(check);
  if (*demo_cmd) return flock2::cli::runDemo(demo);
  if (*run_cmd) return flock2::cli::runCommand(run);
  if (*render_cmd) return flock2::cli::runCommand(render);
  if (*bench_cmd) return flock2::cli::runBench(bench);
  if (*energy_cmd) return flock2::cli::runEnergy(energy);
  if (*waves_cmd) return flock2::cli::runWaves(waves);
  if (*sweep_cmd) return flock2::cli::runSweep(sweep);
  std::printf("%s", app.help().c_str());
  return 0;
}
