#include "run_command.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli_checks.hpp"
#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "run_folder.hpp"
#include "run_outputs.hpp"

namespace flock2::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) {
  g_stop.store(true);
}

}  // namespace

int runCommand(const RunCommandOptions& o) {
  const bool resume = !o.resume.empty();
  if (resume && (!o.scene.empty() || !o.sets.empty() || o.seed >= 0 || !o.out.empty())) {
    std::fprintf(stderr,
                 "error: --resume %s continues the run in that folder with its own scene.toml; "
                 "leave out the scene, --set, --seed and --out\n",
                 o.resume.c_str());
    return 2;
  }
  const std::string scene_path =
      resume ? (std::filesystem::path(o.resume) / "scene.toml").string() : o.scene;
  if (resume && !std::filesystem::exists(scene_path)) {
    std::fprintf(stderr, "error: --resume %s: not a run folder (no scene.toml)\n",
                 o.resume.c_str());
    return 2;
  }
  if (resume && std::filesystem::exists(std::filesystem::path(o.resume) / "summary.csv")) {
    std::fprintf(stderr,
                 "error: --resume %s: the run has finished (summary.csv); nothing to resume\n",
                 o.resume.c_str());
    return 2;
  }
  if (!resume && sceneTakenBySet(o.render ? "render" : "run", o.scene, o.sets)) return 2;
  std::vector<std::string> sets = o.sets;
  // Overrides made from other options, so the loader's messages can name what was typed.
  std::vector<std::pair<std::string, std::string>> typed;
  if (o.seed >= 0) {
    sets.push_back("simulation.seed=" + std::to_string(o.seed));
    typed.push_back({"simulation.seed", "--seed " + std::to_string(o.seed)});
  }
  if (o.render) {  // the render subcommand's options, as overrides the loader checks
    if (!o.size.empty()) {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &tail) != 2) {
        std::fprintf(stderr, "error: --size %s: expected WIDTHxHEIGHT in pixels, e.g. 1280x720\n",
                     o.size.c_str());
        return 2;
      }
      sets.push_back("render.width=" + std::to_string(w));
      sets.push_back("render.height=" + std::to_string(h));
      typed.push_back({"render.width", "--size " + o.size});
      typed.push_back({"render.height", "--size " + o.size});
    }
    if (o.fps > 0) {
      sets.push_back("render.fps=" + std::to_string(o.fps));
      typed.push_back({"render.fps", "--fps " + std::to_string(o.fps)});
    }
    for (const auto& [key, value] : {std::pair<const char*, const std::string&>{"camera", o.camera},
                                     {"colour", o.colour},
                                     {"look", o.look}}) {
      if (value.empty()) continue;
      sets.push_back(std::string("render.") + key + "=\"" + value + "\"");
      typed.push_back({std::string("render.") + key, std::string("--") + key + " " + value});
    }
    if (o.frame > 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", o.frame);
      sets.push_back(std::string("simulation.duration=") + buf);
      std::snprintf(buf, sizeof buf, "%.17g", 0.5 * o.frame);
      sets.push_back(std::string("simulation.settle_time=") + buf);
      std::snprintf(buf, sizeof buf, "%g", o.frame);
      typed.push_back({"simulation.duration", std::string("--frame ") + buf});
      typed.push_back({"simulation.settle_time", std::string("--frame ") + buf});
    }
    sets.push_back("output.render=true");  // so the loader checks the meshes; a still turns it off
  }
  Scene scene;
  try {
    scene = loadScene(scene_path, sets);
    if (o.render && o.frame >= 0) scene.output.render = false;
  } catch (const SceneError& e) {
    for (const std::string& m : e.messages()) {
      std::fprintf(stderr, "error: %s\n", nameTypedOption(m, typed).c_str());
    }
    return 2;
  }
  printSceneWarnings(scene);
  RunOptions run;
  run.out_dir = resume ? std::filesystem::path(o.resume)
                : o.out.empty()
                    ? std::filesystem::path("out") / std::filesystem::path(o.scene).stem()
                    : std::filesystem::path(o.out);
  run.resume = resume;
  if (o.until > 0) {
    run.pause_after = std::lround(o.until / scene.simulation.dt);
    if (run.pause_after <= 0 || double(run.pause_after) * scene.simulation.dt >=
                                    scene.simulation.duration - 0.5 * scene.simulation.dt) {
      std::fprintf(stderr,
                   "error: --until %g: must lie inside the run (0, %g s); leave it out to fly "
                   "the whole run\n",
                   o.until, scene.simulation.duration);
      return 2;
    }
  }
  run.threads = o.threads > 0 ? o.threads : omp_get_num_procs();
  run.dbvt_margin = o.dbvt_margin;
  run.still = o.render && o.frame >= 0;
  run.spawn_only = run.still && o.frame == 0;  // --frame 0: the spawn, no step flown
  {  // An output folder that cannot be written is a usage error, found before the run.
    std::error_code ec;
    std::filesystem::create_directories(run.out_dir, ec);
    const auto probe = run.out_dir / ".flock2-write-test";
    std::FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
    if (!f) {
      std::fprintf(stderr,
                   "error: %s: cannot write the output folder%s%s; pass --out with a "
                   "writable folder\n",
                   run.out_dir.string().c_str(), ec ? " (" : "",
                   ec ? (ec.message() + ")").c_str() : "");
      return 2;
    }
    std::fclose(f);
    std::filesystem::remove(probe, ec);
  }
  // The folder holds this run's files only: an earlier run's (a trajectory.csv this run does not
  // write) would be read as this run's.
  if (const int removed = resume ? 0 : clearEarlierRun(run.out_dir)) {
    std::fprintf(stderr, "run: removed %d file%s of an earlier run from %s\n", removed,
                 removed == 1 ? "" : "s", run.out_dir.string().c_str());
  }
  const bool tty = isatty(fileno(stderr));
  if (!o.quiet) {
    run.progress = [tty](const RunProgress& p) {
      const double frac = p.duration > 0 ? p.time / p.duration : 1.0;
      const double eta = frac > 0 ? p.wall_seconds * (1 - frac) / frac : 0.0;
      std::fprintf(
          stderr, "%srun: t = %.1f / %.1f s (%3.0f%%), %.0f s elapsed, about %.0f s left%s",
          tty ? "\r" : "", p.time, p.duration, 100 * frac, p.wall_seconds, eta, tty ? "   " : "\n");
      if (tty && frac >= 1.0) std::fputc('\n', stderr);
    };
  }
  if (run.spawn_only) {
    std::fprintf(stderr, "run: %s, %lld birds, the spawn only (t = 0, no step) -> %s\n",
                 o.scene.c_str(), static_cast<long long>(scene.birdCount()),
                 run.out_dir.string().c_str());
  } else {
    std::fprintf(stderr, "run: %s%s, %lld birds, %.1f s at dt %.4g s, %d threads -> %s\n",
                 resume ? "resuming " : "", scene_path.c_str(),
                 static_cast<long long>(scene.birdCount()), scene.simulation.duration,
                 scene.simulation.dt, run.threads, run.out_dir.string().c_str());
  }
  // Ctrl-C and SIGTERM finish the current step and close every file.
  run.stop = &g_stop;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    const RunResult r = runScene(scene, run);
    if (!r.resume_note.empty()) std::fprintf(stderr, "warning: %s\n", r.resume_note.c_str());
    if (r.resumed_at > 0) {
      std::fprintf(stderr, "run: resumed at t = %.3f s (step %ld)\n",
                   r.resumed_at * scene.simulation.dt, r.resumed_at);
    }
    if (r.checkpoints > 0) {
      std::fprintf(stderr, "checkpoints: %ld written, %.2f MB each, %.0f ms per checkpoint\n",
                   r.checkpoints, r.checkpoint_bytes / 1e6,
                   1e3 * r.checkpoint_seconds / r.checkpoints);
    }
    if (r.interrupted) {
      const bool paused = run.pause_after > 0 && r.steps >= run.pause_after && !g_stop.load();
      std::fprintf(stderr,
                   "\n%s at t = %.3f s after %ld steps; the outputs up to there "
                   "are complete in %s\n",
                   paused ? "stopped (--until)" : "interrupted", r.steps * scene.simulation.dt,
                   r.steps, run.out_dir.string().c_str());
      if (r.checkpoints > 0) {
        std::fprintf(stderr, "continue with: flock2 run --resume %s\n",
                     run.out_dir.string().c_str());
      }
      return paused ? 0 : 130;
    }
    const FlockMetrics& m = r.last;
    if (r.steps > 0) {
      std::printf("done: %ld steps in %.1f s wall (%.2f ms per step, %.3g bird-steps/s)\n", r.steps,
                  r.wall_seconds, 1e3 * r.step_seconds / r.steps,
                  double(scene.birdCount()) * r.steps / r.step_seconds);
      // The stages are timed by this process only: after a resume, over this piece's steps.
      const StageTimes& s = r.stages;
      const long piece_steps = r.steps - r.resumed_at;
      const double per = 1e3 / double(std::max(1L, piece_steps));
      std::printf(
          "per step%s: Bullet %.2f ms, neighbours %.2f, perception %.2f, flight %.2f, "
          "gather+wrap %.2f ms\n",
          r.resumed_at > 0 ? " (this piece)" : "",
          per * (r.step_seconds - r.resumed_step_seconds - s.total()), per * s.neighbours,
          per * s.perceive, per * s.fly, per * (s.gather + s.wrap));
    }
    std::printf(
        "at t = %.1f s: speed %.2f m/s, polarization %.3f, largest cluster %.3f, "
        "%d sub-flocks, nn distance %.2f m, extents %.1f x %.1f x %.1f m, "
        "boundary birds %.3f\n",
        double(r.steps) * scene.simulation.dt, m.mean_speed, m.polarization,
        m.largest_cluster_fraction, m.subflocks, m.mean_nn_distance, m.extent[0], m.extent[1],
        m.extent[2], m.boundary_fraction);
    if (scene.output.energy) {
      const PowerTerms& e = r.energy;
      std::printf(
          "energy over (%.1f, %.1f] s: P_lift %.3f W, P_drag %.3f W, P_accel %.5f W, "
          "P_turn %.5f W, P_mech %.3f W, speed %.3f m/s, induced power of turning %.4f W\n",
          scene.simulation.settle_time, scene.simulation.duration, e.lift, e.drag, e.accel, e.turn,
          e.mech, e.speed, e.induced_turn);
    }
    if (scene.output.spectrum) {
      std::printf(
          "spectrum from %.1f s: %d spectral events (> %.0f %% above trend), mean event SE "
          "%.4g, low band %.4g, high band %.4g (rad/s^2)^2; analysis %.1f %% of run time\n",
          scene.simulation.settle_time, r.spectral_events, 100 * scene.output.event_threshold,
          r.event_energy, r.low_band_energy, r.high_band_energy,
          100 * r.analysis_seconds / r.wall_seconds);
    }
    if (r.frames > 0 || run.still) {
      std::printf("render: %ld frame%s at %lldx%lld in %.1f s (%.1f ms per frame)\n",
                  r.frames + (run.still ? 1 : 0), r.frames + run.still == 1 ? "" : "s",
                  static_cast<long long>(scene.render.width),
                  static_cast<long long>(scene.render.height), r.render_seconds,
                  1000 * r.render_seconds / double(r.frames + (run.still ? 1 : 0)));
    }
    if (run.still) std::printf("still: %s\n", (run.out_dir / "still.png").string().c_str());
    const bool obstacles = !scene.obstacles.empty(), predators = !scene.predators.empty();
    if (obstacles) {
      std::printf("obstacles: %ld collisions (new bird-obstacle contacts), %ld ground contacts\n",
                  r.obstacle_collisions, r.ground_collisions);
    }
    if (predators) {
      const double minutes = r.steps * scene.simulation.dt / 60.0;
      std::printf("predators: %ld catches from %ld strikes (%.2f catches per minute)\n", r.catches,
                  r.strikes, minutes > 0 ? r.catches / minutes : 0.0);
    }
    // The figures and the video (the same as flock2.run() in Python leaves).
    const RunFolderFiles folder = finishRunFolder(scene, o.scene, run.out_dir, r, run.still);
    const bool series_png = folder.series_png;
    std::string listed;
    for (const std::string& f : folder.files) listed += (listed.empty() ? "" : ", ") + f;
    std::printf("outputs: %s/{%s}\n", run.out_dir.string().c_str(), listed.c_str());
    // What to look at next.
    const std::string d = run.out_dir.string();
    const bool analysable = scene.output.trajectory_every > 0 || scene.output.observables;
    std::string next =
        run.still      ? "open " + d + "/still.png"
        : r.frames > 0 ? "play " + d + "/video.mp4 (or the frames in " + d + "/frames)"
        : series_png   ? "open " + d + "/series.png (order, spacing, speed and height over time)"
                       : "plot " + d + "/series.csv (columns in README, \"Outputs of flock2 run\")";
    next += analysable ? "; flock2 analyze " + d + " sets the flock beside real starling flocks"
                       : "; for the field observables add --set output.observables=true and run "
                         "flock2 analyze " +
                             d;
    std::printf("next: %s\n", next.c_str());
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const NonFiniteError& e) {
    std::fprintf(stderr, "\nerror: the run stopped: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace flock2::cli
