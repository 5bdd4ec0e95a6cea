#include "analyze_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <unistd.h>

#include "flock2/analysis/field_observables.hpp"
#include "flock2/analysis/field_reference.hpp"
#include "flock2/analysis/flock_clusters.hpp"
#include "flock2/analysis/kymograph.hpp"
#include "flock2/analysis/line_fit.hpp"
#include "flock2/analysis/turn_propagation.hpp"
#include "flock2/io/csv_reader.hpp"
#include "flock2/io/csv_writer.hpp"
#include "flock2/io/h5md_reader.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "plots.hpp"

namespace flock2::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A progress line at most once a wall second: rewritten in place on a terminal, one line each
// otherwise; finish() ends it.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr))) {}
  template <class... A>
  void show(const char* format, A... args) {
    if (quiet_ || std::chrono::steady_clock::now() < next_) return;
    next_ = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    std::fprintf(stderr, "%s", tty_ ? "\r" : "");
    std::fprintf(stderr, format, args...);
    std::fprintf(stderr, "%s", tty_ ? "   " : "\n");
    shown_ = true;
  }
  void finish() {
    if (shown_ && tty_) std::fprintf(stderr, "\n");
    shown_ = false;
    next_ = {};
  }

 private:
  bool quiet_, tty_, shown_ = false;
  std::chrono::steady_clock::time_point next_{};
};

// A bad input: reported in one line, exit code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A snapshot time [s] for a message, with every digit a trajectory keeps.
std::string timeText(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  return buf;
}

// The error for a snapshot at `time` [s] that does not come after the one before it at
// `previous` [s]; `where` names the file and line or frame.
InputError timesNotIncreasing(const std::string& where, double time, double previous) {
  return InputError(where + " at t = " + timeText(time) +
                    " s does not follow the one before it (t = " + timeText(previous) +
                    " s); a trajectory's times must increase: remove the repeated or "
                    "out-of-order snapshots, or write the trajectory again with flock2 run");
}

// The snapshots of trajectory.csv with from <= t <= to, every bird, continuous in time.
FlockTracks readTrajectory(const fs::path& file, const PeriodicBox& box, double from, double to,
                           Progress& progress) {
  CsvReader csv(file);
  const int c_step = csv.require("step"), c_time = csv.require("time_s"),
            c_bird = csv.require("bird"), c_x = csv.require("x_m"), c_v = csv.require("vx_mps");
  const int c_q = csv.column("qw"), c_w = csv.column("wx_radps");
  const bool attitude = c_q >= 0 && c_w >= 0;
  FlockTracks tracks;
  std::vector<Vec3> p, v, w;
  std::vector<Quat> q;
  double step = kNaN, time = 0;
  auto flush = [&] {
    if (p.empty()) return;
    if (time >= from - 1e-9 && time <= to + 1e-9) {
      if (!tracks.time.empty() && p.size() != tracks.birds) {
        throw InputError(file.string() + ": the snapshot at t = " + std::to_string(time) +
                         " s has " + std::to_string(p.size()) + " birds, the first had " +
                         std::to_string(tracks.birds));
      }
      tracks.append(time, p, v, box, attitude ? std::span<const Quat>(q) : std::span<const Quat>{},
                    attitude ? std::span<const Vec3>(w) : std::span<const Vec3>{});
      progress.show("analyze: read %zu snapshots (t = %.1f s)", tracks.samples(), time);
    }
    p.clear(), v.clear(), q.clear(), w.clear();
  };
  std::vector<double> row;
  while (csv.next(row)) {
    if (row[std::size_t(c_step)] != step) {
      flush();
      const bool first = std::isnan(step);
      const double previous = time;
      step = row[std::size_t(c_step)], time = row[std::size_t(c_time)];
      if (!first && !(time > previous)) {
        throw timesNotIncreasing(
            file.string() + ":" + std::to_string(csv.line()) + ": the snapshot", time, previous);
      }
      if (time > to + 1e-9) break;
    }
    if (row[std::size_t(c_bird)] != double(p.size())) {
      throw InputError(file.string() + ":" + std::to_string(csv.line()) + ": bird " +
                       std::to_string(long(row[std::size_t(c_bird)])) + " out of order (expected " +
                       std::to_string(p.size()) + ")");
    }
    auto vec = [&](int c) {
      return Vec3(row[std::size_t(c)], row[std::size_t(c + 1)], row[std::size_t(c + 2)]);
    };
    p.push_back(vec(c_x));
    v.push_back(vec(c_v));
    if (attitude) {
      q.emplace_back(row[std::size_t(c_q)], row[std::size_t(c_q + 1)], row[std::size_t(c_q + 2)],
                     row[std::size_t(c_q + 3)]);
      w.push_back(vec(c_w));
    }
  }
  flush();
  progress.finish();
  return tracks;
}

// The frames of trajectory.h5 (H5MD) with from <= t <= to, as readTrajectory does for the CSV.
FlockTracks readH5mdTrajectory(const fs::path& file, const PeriodicBox& box, double from, double to,
                               Progress& progress) {
  const H5mdReader h5(file);
  FlockTracks tracks;
  FlockSnapshot frame;
  for (std::size_t k = 0; k < h5.frames(); ++k) {
    const double time = h5.times()[k];
    if (k > 0 && !(time > h5.times()[k - 1])) {
      throw timesNotIncreasing(file.string() + ": frame " + std::to_string(k) + " (from 0)", time,
                               h5.times()[k - 1]);
    }
    if (time < from - 1e-9) continue;
    if (time > to + 1e-9) break;
    h5.read(k, frame);
    tracks.append(
        time, frame.position, frame.velocity, box,
        h5.hasAttitude() ? std::span<const Quat>(frame.orientation) : std::span<const Quat>{},
        h5.hasAttitude() ? std::span<const Vec3>(frame.angular_velocity) : std::span<const Vec3>{});
    progress.show("analyze: read %zu snapshots (t = %.1f s)", tracks.samples(), time);
  }
  progress.finish();
  return tracks;
}

// One snapshot from final_state.csv (when the run wrote no trajectory).
FlockTracks readFinalState(const fs::path& file, const PeriodicBox& box, double time) {
  CsvReader csv(file);
  const int c_x = csv.require("x_m"), c_v = csv.require("vx_mps"), c_q = csv.require("qw"),
            c_w = csv.require("wx_radps");
  std::vector<Vec3> p, v, w;
  std::vector<Quat> q;
  std::vector<double> r;
  while (csv.next(r)) {
    auto vec = [&](int c) {
      return Vec3(r[std::size_t(c)], r[std::size_t(c + 1)], r[std::size_t(c + 2)]);
    };
    p.push_back(vec(c_x)), v.push_back(vec(c_v)), w.push_back(vec(c_w));
    q.emplace_back(r[std::size_t(c_q)], r[std::size_t(c_q + 1)], r[std::size_t(c_q + 2)],
                   r[std::size_t(c_q + 3)]);
  }
  FlockTracks tracks;
  if (!p.empty()) tracks.append(time, p, v, box, q, w);
  return tracks;
}

// The tracks of `members` over samples [first, last], starting from `start` (their unwrapped
// positions at `first`).
FlockTracks subTracks(const FlockTracks& all, const std::vector<int>& members,
                      const std::vector<Vec3>& start, std::size_t first, std::size_t last,
                      const PeriodicBox& box) {
  FlockTracks sub;
  std::vector<Vec3> p(members.size()), v(members.size()), w;
  std::vector<Quat> q;
  for (std::size_t t = first; t <= last; ++t) {
    q.clear(), w.clear();
    for (std::size_t m = 0; m < members.size(); ++m) {
      const std::size_t k = all.at(t, std::size_t(members[m]));
      p[m] = t == first ? start[m] : all.position[k];
      v[m] = all.velocity[k];
      if (all.hasAttitude()) q.push_back(all.orientation[k]), w.push_back(all.angular_velocity[k]);
    }
    sub.append(all.time[t], p, v, box, q, w);
  }
  return sub;
}

std::span<const Vec3> sampleOf(const std::vector<Vec3>& x, const FlockTracks& t, std::size_t k) {
  return {x.data() + k * t.birds, t.birds};
}

struct Stats {
  double mean = kNaN, sd = kNaN, min = kNaN, max = kNaN;
  int n = 0;
};

Stats statsOf(const std::vector<double>& x, bool fold) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (double v : x) {
    if (!std::isfinite(v)) continue;
    if (fold) v = std::min(v, 180.0 - v);
    sum += v, sum2 += v * v, ++s.n;
    s.min = s.n == 1 ? v : std::min(s.min, v);
    s.max = s.n == 1 ? v : std::max(s.max, v);
  }
  if (s.n) {
    s.mean = sum / s.n;
    s.sd = std::sqrt(std::max(0.0, sum2 / s.n - s.mean * s.mean));
  }
  return s;
}

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "–" : (v > 0 ? "∞" : "−∞");
  char buf[32];
  std::snprintf(buf, sizeof buf,
                std::abs(v) >= 100  ? "%.0f"
                : std::abs(v) >= 10 ? "%.1f"
                                    : "%.3g",
                v);
  return buf;
}

// Text for a Markdown table cell: '|' escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// The table rows: each field value beside this run's values of its column.
std::string fieldTable(const std::map<std::string, std::vector<double>>& values) {
  std::ostringstream md;
  md << "| observable | field | source | judged range (basis) | this run | in range |\n"
     << "|---|---|---|---|---|---|\n";
  for (const FieldReference& ref : fieldReferences()) {
    const auto it = values.find(ref.column);
    const Stats s = it == values.end() ? Stats{} : statsOf(it->second, ref.fold);
    std::string ours = "–", verdict = "not measured";
    if (s.n == 0 && it != values.end() && !it->second.empty() && std::isinf(it->second[0])) {
      ours = "∞ (no travel)", verdict = "**no**";
    }
    if (s.n == 1) ours = number(s.mean);
    if (s.n > 1) {
      ours =
          number(s.mean) + " ± " + number(s.sd) + " [" + number(s.min) + ", " + number(s.max) + "]";
    }
    if (s.n > 0) verdict = s.mean >= ref.low && s.mean <= ref.high ? "yes" : "**no**";
    md << "| " << cell(ref.observable) << " | " << cell(ref.published) << " | " << ref.source
       << " | " << number(ref.low) << " – " << number(ref.high) << " (" << ref.basis << ") | "
       << ours << " | " << verdict << " |\n";
  }
  return md.str();
}

// The flock's milling over the snapshots or rows, for field.md (no field value).
std::string millingText(const std::map<std::string, std::vector<double>>& values) {
  const auto it = values.find("milling");
  const Stats m = it == values.end() ? Stats{} : statsOf(it->second, false);
  const std::string what =
      "its milling |⟨r̂ × v̂⟩| (Couzin et al. 2002; 1 a rotating mill, ~0 a translating flock) ";
  if (m.n == 0) return what + "is not in the data";
  return what + "is " + number(m.mean) + " [" + number(m.min) + ", " + number(m.max) + "]";
}

}  // namespace

int runAnalyze(const AnalyzeOptions& o) {
  try {
    const fs::path dir = o.run_dir;
    if (!fs::is_directory(dir) || !fs::exists(dir / "scene.toml")) {
      throw InputError(o.run_dir +
                       ": not a run folder (no scene.toml); give the folder `flock2 run` wrote");
    }
    const Scene scene = loadScene(dir / "scene.toml");
    const PeriodicBox box = scene.periodicBox();
    const double from = o.from >= 0 ? o.from : scene.simulation.settle_time;
    const double to = o.to >= 0 ? o.to : scene.simulation.duration;
    if (!(to >= from)) throw InputError("--from must not be after --to");
    const fs::path out = o.out.empty() ? dir / "analysis" : fs::path(o.out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec)
      throw InputError(out.string() + ": cannot create the output folder (" + ec.message() + ")");

    // Without a trajectory, the run's own observables.csv (output.observables) is the table.
    // trajectory.h5 (output.trajectory_format = "h5md") or trajectory.csv.
    const fs::path trajectory =
        fs::exists(dir / "trajectory.h5") ? dir / "trajectory.h5" : dir / "trajectory.csv";
    const bool have_trajectory = fs::exists(trajectory);
    if (!have_trajectory && fs::exists(dir / "observables.csv")) {
      CsvReader csv(dir / "observables.csv");
      std::map<std::string, std::vector<double>> values;
      std::vector<double> row;
      const int c_time = csv.require("time_s");
      long rows = 0;
      while (csv.next(row)) {
        const double t = row[std::size_t(c_time)];
        if (t < from - 1e-9 || t > to + 1e-9) continue;
        for (std::size_t c = 0; c < row.size(); ++c) values[csv.columns()[c]].push_back(row[c]);
        ++rows;
      }
      if (rows == 0)
        throw InputError((dir / "observables.csv").string() + ": no row between " + number(from) +
                         " and " + number(to) + " s");
      std::ostringstream md;
      md << "# Field observables: " << o.run_dir << "\n\nScene `" << scene.source << "`, "
         << scene.birdCount() << " birds; " << rows << " rows of the run's observables.csv from "
         << number(values["time_s"].front()) << " to " << number(values["time_s"].back())
         << " s. This run: mean ± s.d. over the rows [min, max].\n\n"
         << fieldTable(values) << "\nContext (no field value): " << millingText(values)
         << ".\n\nNo trajectory (set output.trajectory_every): no C(r) curves, ξ against L fit, "
            "turn propagation or kymograph.\n";
      std::ofstream(out / "field.md") << md.str();
      std::printf("analyze: %ld rows of %s -> %s\n%s", rows, (dir / "observables.csv").c_str(),
                  (out / "field.md").c_str(), md.str().c_str());
      return 0;
    }

    // The snapshots: the trajectory, or the final state alone.
    FlockTracks tracks;
    Progress progress(o.quiet);
    if (have_trajectory) {
      tracks = trajectory.extension() == ".h5"
                   ? readH5mdTrajectory(trajectory, box, from, to, progress)
                   : readTrajectory(trajectory, box, from, to, progress);
    } else if (fs::exists(dir / "final_state.csv")) {
      tracks = readFinalState(dir / "final_state.csv", box, scene.simulation.duration);
      std::printf(
          "analyze: no trajectory.csv or trajectory.h5 (set output.trajectory_every); one "
          "snapshot from final_state.csv, no turns or kymograph\n");
    }
    if (tracks.samples() == 0) {
      throw InputError(o.run_dir + ": no snapshot between " + number(from) + " and " + number(to) +
                       " s (trajectory.csv, trajectory.h5 or final_state.csv)");
    }

    // Which samples get the snapshot observables.
    std::vector<std::size_t> chosen;
    if (!o.at.empty()) {
      for (double t : o.at) {
        const auto it =
            std::min_element(tracks.time.begin(), tracks.time.end(),
                             [&](double a, double b) { return std::abs(a - t) < std::abs(b - t); });
        if (std::abs(*it - t) > 0.5 * o.every + 1e-9 && tracks.samples() > 1) {
          throw InputError("--at " + number(t) + ": no snapshot near it (the trajectory covers " +
                           number(tracks.time.front()) + "-" + number(tracks.time.back()) + " s)");
        }
        chosen.push_back(std::size_t(it - tracks.time.begin()));
      }
    } else {
      double next = tracks.time.front();
      for (std::size_t k = 0; k < tracks.samples(); ++k) {
        if (tracks.time[k] + 1e-9 >= next) chosen.push_back(k), next = tracks.time[k] + o.every;
      }
    }

    FieldParams fp;
    fp.link_distance = scene.output.cluster_distance;
    fp.min_subflock = int(scene.output.min_subflock);
    CsvWriter observables(out / "observables.csv", observableColumns());
    CsvWriter correlation(out / "correlation.csv",
                          {"time_s", "cluster", "birds", "r_m", "c_velocity", "c_speed", "pairs"});
    CsvWriter lengths(out / "correlation_lengths.csv",
                      {"time_s", "cluster", "birds", "L_m", "xi_velocity_m", "xi_speed_m"});
    std::map<std::string, std::vector<double>> values;  // per column, over snapshots
    std::vector<double> xi_L, xi_v, xi_s, r1_all;
    // Splits and merges between consecutive snapshots (parts of at least --event-min birds).
    CsvWriter events(out / "cluster_events.csv", {"time_s", "subflocks", "splits", "merges"});
    std::vector<int> previous_labels;
    int splits = 0, merges = 0;
    const auto wall0 = std::chrono::steady_clock::now();
    for (std::size_t s = 0; s < chosen.size(); ++s) {
      const std::size_t k = chosen[s];
      const double t = tracks.time[k];
      progress.show("analyze: snapshot %zu/%zu (t = %.1f s)", s + 1, chosen.size(), t);
      const FieldObservables f = measureField(sampleOf(tracks.position, tracks, k),
                                              sampleOf(tracks.velocity, tracks, k), box, fp);
      const std::vector<double> row = observableValues(t, f);
      observables.row(row);
      for (std::size_t c = 0; c < row.size(); ++c) values[observableColumns()[c]].push_back(row[c]);
      for (const ClusterCorrelation& cc : f.correlations) {
        const CorrelationFunction& cf = cc.function;
        for (std::size_t b = 0; b < cf.r.size(); ++b) {
          correlation.row({t, double(cc.cluster), double(cc.birds), cf.r[b], cf.velocity[b],
                           cf.speed[b], double(cf.pairs[b])});
        }
        lengths.row(
            {t, double(cc.cluster), double(cc.birds), cf.size, cf.xi_velocity, cf.xi_speed});
        if (cc.birds >= fp.correlation_min_birds && std::isfinite(cf.xi_velocity) &&
            std::isfinite(cf.xi_speed)) {
          xi_L.push_back(cf.size), xi_v.push_back(cf.xi_velocity), xi_s.push_back(cf.xi_speed);
        }
      }
      r1_all.insert(r1_all.end(), f.spacing.r1.begin(), f.spacing.r1.end());
      const FlockClusters labels =
          findClusters(sampleOf(tracks.position, tracks, k), box, fp.link_distance);
      ClusterEvents e;
      if (!previous_labels.empty()) e = clusterEvents(previous_labels, labels.label, o.event_min);
      splits += e.splits, merges += e.merges;
      events.row({t, double(f.subflocks), double(e.splits), double(e.merges)});
      previous_labels = labels.label;
    }
    events.close();
    const double per_snapshot =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() /
        double(chosen.size());
    progress.finish();
    observables.close(), correlation.close(), lengths.close();
    const LineFit fit_v = fitThroughOrigin(xi_L, xi_v), fit_s = fitThroughOrigin(xi_L, xi_s);
    values["xi_velocity_slope"] = {xi_L.size() >= 2 ? fit_v.slope : kNaN};
    values["xi_speed_slope"] = {xi_L.size() >= 2 ? fit_s.slope : kNaN};

    // r1 histogram, pooled over the snapshots.
    {
      const double width = 0.1;
      std::vector<long> counts;
      for (double r : r1_all) {
        if (!std::isfinite(r)) continue;
        const std::size_t b = std::size_t(r / width);
        if (b >= counts.size()) counts.resize(b + 1, 0);
        ++counts[b];
      }
      CsvWriter hist(out / "r1_histogram.csv", {"r1_m", "birds", "fraction"});
      for (std::size_t b = 0; b < counts.size(); ++b) {
        hist.row({(double(b) + 0.5) * width, double(counts[b]),
                  double(counts[b]) / double(r1_all.size())});
      }
    }

    // Turn propagation and the kymograph need a time series.
    std::string turn_note = "no trajectory: no turn analysed", kymo_note = "no kymograph";
    bool have_turn = false, have_kymo = false, have_reach = false;
    LineFit turn_fit;
    const bool along_flight = o.kymograph_axis == "velocity";
    const char* kymo_axis = along_flight ? "mean velocity" : "long axis";
    if (tracks.samples() >= 3) {
      const FlockClusters at0 =
          findClusters(sampleOf(tracks.position, tracks, 0), box, fp.link_distance);
      const std::vector<int> flock0 = at0.members(0);
      // The kymograph of the whole window, for the flock at its start.
      std::vector<Vec3> start0;
      for (int i : flock0) start0.push_back(at0.unwrapped[std::size_t(i)]);
      KymographParams kp;
      kp.bins = o.bins;
      kp.axis = along_flight ? KymographAxis::kVelocity : KymographAxis::kLong;
      const Kymograph kymo =
          measureKymograph(subTracks(tracks, flock0, start0, 0, tracks.samples() - 1, box), kp);
      {
        CsvWriter kcsv(out / "kymograph.csv",
                       {"time_s", "position_m", kymo.signal, "bank_deg", "birds"});
        const std::size_t B = kymo.position.size();
        for (std::size_t t = 0; t < kymo.time.size(); ++t) {
          for (std::size_t b = 0; b < B; ++b) {
            kcsv.row({kymo.time[t], kymo.position[b], kymo.activity[t * B + b],
                      kymo.bank.empty() ? kNaN : kymo.bank[t * B + b], double(kymo.birds[b])});
          }
        }
      }
      const double kymograph_speed = std::abs(kymo.wave_speed);
      have_kymo = true;
      // Along the flight, the sign says which way a signal travels.
      const auto direction = [&](double speed) -> const char* {
        if (!along_flight || !std::isfinite(speed)) return "";
        return speed > 0 ? ", forward (with the flight)" : ", backward (against the flight)";
      };
      char bank_part[512] = "; no attitude in the tracks, no bank angle";
      if (!kymo.bank.empty()) {
        const std::size_t far = kymo.bank_reach_alignment.size();
        std::snprintf(bank_part, sizeof bank_part,
                      "; of the bins' mean bank angle: lag %.3f s, wave speed %s m/s%s "
                      "(alignment %.2f); over bins 1-%zu apart (kymograph_reach.csv) %s m/s%s, "
                      "fitted out to %.1f m (aligned >= %.2f without a break), the alignment "
                      "%.2f at %.1f m",
                      kymo.bank_lag, number(std::abs(kymo.bank_wave_speed)).c_str(),
                      direction(kymo.bank_wave_speed), kymo.bank_alignment, far,
                      number(std::abs(kymo.bank_reach_speed)).c_str(),
                      direction(kymo.bank_reach_speed), kymo.bank_reach_distance,
                      kp.reach_alignment, far ? kymo.bank_reach_alignment.back() : kNaN,
                      double(far) * kymo.bin_width);
        have_reach = true;
        CsvWriter rcsv(out / "kymograph_reach.csv",
                       {"bins_apart", "separation_m", "bank_lag_s", "bank_alignment"});
        for (std::size_t a = 0; a < far; ++a) {
          rcsv.row({double(a + 1), double(a + 1) * kymo.bin_width, kymo.bank_reach_lag[a],
                    kymo.bank_reach_alignment[a]});
        }
      }
      char buf[1024];
      std::snprintf(buf, sizeof buf,
                    "kymograph of the %zu birds of the flock at %.1f s, %d bins of %.2f m along "
                    "its %s, %.1f-%.1f s: best lag between neighbouring bins %.3f s, wave "
                    "speed %s m/s%s (alignment %.2f; 1 = bins are shifted copies)%s",
                    flock0.size(), tracks.time.front(), o.bins, kymo.bin_width, kymo_axis,
                    tracks.time.front(), tracks.time.back(), kymo.lag,
                    number(std::abs(kymo.wave_speed)).c_str(), direction(kymo.wave_speed),
                    kymo.alignment, bank_part);
      kymo_note = buf;

      // The turn window: given, or where the flock's mean velocity turns most.
      std::size_t first = 0, last = tracks.samples() - 1;
      if (!o.turn.empty()) {
        double a = 0, b = 0;
        char tail = 0;
        if (std::sscanf(o.turn.c_str(), "%lf:%lf%c", &a, &b, &tail) != 2 || !(b > a)) {
          throw InputError("--turn " + o.turn + ": expected START:END in seconds, e.g. 20:23");
        }
        while (first < last && tracks.time[first] < a - 1e-9) ++first;
        while (last > first && tracks.time[last] > b + 1e-9) --last;
      } else {
        auto meanVelocity = [&](std::size_t t) {
          Vec3 m = Vec3::Zero();
          for (int i : flock0) m += tracks.velocity[tracks.at(t, std::size_t(i))];
          return m;
        };
        double best = -1;
        for (std::size_t a = 0, b = 0; a < tracks.samples(); ++a) {
          b = std::max(b, a);
          while (b + 1 < tracks.samples() && tracks.time[b] < tracks.time[a] + o.turn_length - 1e-9)
            ++b;
          if (tracks.time[b] < tracks.time[a] + o.turn_length - 1e-9) break;
          const double turned = angleDeg(meanVelocity(a), meanVelocity(b));
          if (turned > best) best = turned, first = a, last = b;
        }
      }
      if (last < first + 2) {
        throw InputError("--turn " + o.turn + ": holds " + std::to_string(last - first + 1) +
                         " snapshots, at least 3 are needed (the trajectory covers " +
                         number(tracks.time.front()) + "-" + number(tracks.time.back()) +
                         " s; widen --turn or lower output.trajectory_every)");
      }
      {
        const FlockClusters c =
            findClusters(sampleOf(tracks.position, tracks, first), box, fp.link_distance);
        const std::vector<int> flock = c.members(0);
        std::vector<Vec3> start;
        for (int i : flock) start.push_back(c.unwrapped[std::size_t(i)]);
        const TurnPropagation turn =
            measureTurnPropagation(subTracks(tracks, flock, start, first, last, box));
        CsvWriter pcsv(out / "propagation.csv", {"bird", "rank", "turn_time_s", "distance_m",
                                                 "peak_radial_acceleration_mps2", "turned"});
        for (std::size_t m = 0; m < flock.size(); ++m) {
          pcsv.row({double(flock[m]), double(turn.rank[m]), turn.turn_time[m], turn.distance[m],
                    turn.peak[m], double(turn.turned[m])});
        }
        const bool collective = turn.heading_change_deg >= o.min_turn;
        // Both speeds are judged only for a collective turn: without one, a lag is noise.
        if (collective) {
          values["propagation_speed_mps"] = {turn.fit.slope};
          values["kymograph_speed_mps"] = {kymograph_speed};
        }
        turn_fit = turn.fit;
        have_turn = true;
        std::snprintf(buf, sizeof buf,
                      "turn of the %zu-bird flock over %.1f-%.1f s (%s): its mean velocity turned "
                      "%.1f deg; %d birds peaked inside the window; distance from the first "
                      "turners against their turning time: %.2f m/s (r^2 %.2f), 10-90 %% of the "
                      "birds turned within %.2f s%s",
                      flock.size(), tracks.time[first], tracks.time[last],
                      o.turn.empty() ? "the window where it turned most" : "--turn",
                      turn.heading_change_deg, turn.turned_birds, turn.fit.slope, turn.fit.r2,
                      turn.spread,
                      collective ? ""
                                 : "; less than --min-turn, so not a collective turn and "
                                   "not judged");
        turn_note = buf;
      }
    }

    // The table: the field beside this run.
    {
      std::ostringstream md;
      md << "# Field observables: " << o.run_dir << "\n\n"
         << "Scene `" << scene.source << "`, " << scene.birdCount() << " birds; " << chosen.size()
         << " snapshots from " << number(tracks.time[chosen.front()]) << " to "
         << number(tracks.time[chosen.back()]) << " s (every " << number(o.every)
         << " s); the flock is the largest cluster (birds linked within "
         << number(fp.link_distance)
         << " m). This run: mean ± s.d. over the snapshots [min, max].\n\n";
      md << fieldTable(values);
      const Stats fraction = statsOf(values["flock_fraction"], false);
      const Stats subflocks = statsOf(values["subflocks"], false);
      md << "\nContext (no field value): the flock holds " << number(fraction.mean)
         << " of the birds on average, " << millingText(values) << ", with "
         << number(subflocks.mean) << " sub-flocks of at least " << fp.min_subflock
         << " birds; between snapshots " << splits << " splits and " << merges
         << " merges of parts of at least " << o.event_min
         << " birds (cluster_events.csv); ξ against L was fitted through the origin over "
         << xi_L.size() << " (cluster, snapshot) points of clusters of at least "
         << fp.correlation_min_birds << " birds (speed: slope "
         << number(values["xi_speed_slope"][0]) << ").\n\n- " << turn_note << "\n- " << kymo_note
         << "\n\nAnalysis cost: " << number(per_snapshot) << " s per snapshot of " << tracks.birds
         << " birds.\n";
      std::ofstream(out / "field.md") << md.str();
    }

    // Figures.
    const std::string d = out.string();
    std::ostringstream gp;
    gp << "set datafile separator ','\nset terminal pngcairo size 900,600 font ',11'\nset grid\n"
       << "set output '" << d
       << "/correlation.png'\nset title 'connected correlation of the flock "
          "(Cavagna et al. 2010)'\nset xlabel 'distance r [m]'\nset ylabel 'C(r)'\nset key top "
          "right\nset yrange [-1:1.1]\n"
       << "plot 0 with lines lc rgb '#888888' notitle";
    const std::vector<std::size_t> shown = {0, chosen.size() / 2, chosen.size() - 1};
    for (std::size_t s : shown) {
      const double t = tracks.time[chosen[s]];
      gp << ", \\\n  '" << d << "/correlation.csv' every ::1 using 4:((abs($1 - "
         << std::to_string(t) << ") < 1e-3 && $2 == 0) ? $5 : 1/0) with linespoints pt 7 ps 0.4 "
         << "title 'velocity, t = " << number(t) << " s', \\\n  '" << d
         << "/correlation.csv' every ::1 using 4:((abs($1 - " << std::to_string(t)
         << ") < 1e-3 && $2 == 0) ? $6 : 1/0) with lines dt 2 title 'speed, t = " << number(t)
         << " s'";
    }
    gp << "\nreset\nset datafile separator ','\nset terminal pngcairo size 900,600 font ',11'\n"
       << "set grid\nset output '" << d
       << "/xi_vs_L.png'\nset title 'correlation length against "
          "flock size'\nset xlabel 'flock size L [m]'\nset ylabel 'correlation length xi [m]'\n"
       << "set key top left\nset xrange [0:*]\nset yrange [0:*]\n"
       << "plot '" << d
       << "/correlation_lengths.csv' every ::1 using 4:5 with points pt 7 ps 0.6 "
          "title 'velocity', '"
       << d
       << "/correlation_lengths.csv' every ::1 using 4:6 with points "
          "pt 6 ps 0.6 title 'speed', 0.35*x with lines lw 2 lc rgb '#d62728' title 'starlings: xi "
          "= 0.35 L (Cavagna 2010)', "
       << (std::isfinite(fit_v.slope) ? fit_v.slope : 0.0)
       << "*x with lines dt 2 lc rgb '#1f77b4' title 'this run (velocity fit)'\n"
       << "reset\nset datafile separator ','\nset terminal pngcairo size 900,500 font ',11'\n"
       << "set grid\nset output '" << d
       << "/r1_histogram.png'\nset title 'nearest-neighbour "
          "distance of the flock'\nset xlabel 'r1 [m]'\nset ylabel 'fraction of birds'\n"
       << "set style fill solid 0.6\nset boxwidth 0.09\nset xrange [0:*]\n"
       << "set arrow from 0.68, graph 0 to 0.68, graph 1 nohead dt 2 lc rgb '#d62728'\n"
       << "set arrow from 1.51, graph 0 to 1.51, graph 1 nohead dt 2 lc rgb '#d62728'\n"
       << "plot '" << d
       << "/r1_histogram.csv' every ::1 using 1:3 with boxes lc rgb '#1f77b4' "
          "title 'this run (uncorrected, pooled)', 1/0 dt 2 lc rgb '#d62728' title 'starling "
          "flocks: mean r1 0.68-1.51 m'\n";
    if (have_kymo) {
      gp << "reset\nset datafile separator ','\nset terminal pngcairo size 1100,800 font ',11'\n"
         << "set output '" << d
         << "/kymograph.png'\nset multiplot layout 2,1 title "
            "'kymograph: birds binned along the flock''s "
         << kymo_axis << " (bins follow the birds)'\n"
         << "set xlabel 'time [s]'\nset ylabel 'position along the " << kymo_axis << " [m]'\n"
         << "set autoscale xfix\nset autoscale yfix\nset palette rgbformulae 33,13,10\n"
         << "set cblabel 'mean |angular acceleration| [rad/s^2]'\nset logscale cb\n"
         << "plot '" << d
         << "/kymograph.csv' every ::1 using 1:2:($3 > 0 ? $3 : 1e-3) with image notitle\n"
         << "unset logscale cb\nset palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\n"
         << "set cblabel 'mean bank angle [deg] (+ right wing down)'\nset cbrange [-45:45]\n"
         << "plot '" << d << "/kymograph.csv' every ::1 using 1:2:4 with image notitle\n"
         << "unset multiplot\n";
    }
    if (have_turn) {
      gp << "reset\nset datafile separator ','\nset terminal pngcairo size 900,600 font ',11'\n"
         << "set grid\nset output '" << d
         << "/propagation.png'\nset title 'turn propagation "
            "(Attanasi et al. 2014): distance from the first turners'\nset xlabel 'turning time "
            "[s]'\n"
         << "set ylabel 'distance from the first turners [m]'\nset key top left\n"
         << "plot '" << d
         << "/propagation.csv' every ::1 using 3:($6 > 0 ? $4 : 1/0) with points pt 7 ps 0.3 "
            "title 'birds that turned in the window', "
         << turn_fit.slope << "*x + " << turn_fit.intercept
         << " with lines lw 2 lc rgb '#d62728' title 'fit: " << number(turn_fit.slope)
         << " m/s (r^2 " << number(turn_fit.r2) << ")'\n";
    }
    runGnuplot(out / "analysis.gp", gp.str());

    std::printf(
        "analyze: %zu snapshots of %zu birds (%.2f s each) -> %s/{field.md, observables.csv, "
        "correlation.csv, correlation_lengths.csv, cluster_events.csv, r1_histogram.csv%s%s, PNG "
        "figures}\n",
        chosen.size(), tracks.birds, per_snapshot, d.c_str(), have_turn ? ", propagation.csv" : "",
        !have_kymo   ? ""
        : have_reach ? ", kymograph.csv, kymograph_reach.csv"
                     : ", kymograph.csv");
    std::ifstream table(out / "field.md");
    std::printf("%s", std::string(std::istreambuf_iterator<char>(table), {}).c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace flock2::cli
