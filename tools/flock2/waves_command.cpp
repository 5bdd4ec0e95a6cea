#include "waves_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "plots.hpp"
#include "scene_set.hpp"

namespace flock2::cli {

int runWaves(const WavesOptions& o) {
  const std::vector<SetMember> members = {{"waves-flock2", "Flock2 (torque-driven)"},
                                          {"waves-reynolds", "Reynolds"}};
  const auto scenes = loadSet(o.scenes, members, o.sets, "output.spectrum=true");
  if (!scenes) return 2;
  const auto results = runSet(*scenes, members, o.out, o.threads, o.quiet);
  if (!results) return 1;
  const std::filesystem::path out(o.out);
  std::ofstream csv(out / "summary.csv"), md(out / "summary.md");
  csv << "model,birds,duration_s,settle_s,threshold,events,mean_event_se,low_band,high_band,"
         "analysis_fraction\n";
  md << "| model | birds | events (> threshold) | mean event SE | low band (< 25 Hz) | high band "
        "(75-100 Hz) | analysis share of run time |\n|---|---:|---:|---:|---:|---:|---:|\n";
  // One colour range for both spectrograms, so that the pair compares by eye.
  std::vector<std::filesystem::path> dirs;
  for (const SetMember& m : members) dirs.push_back(out / m.stem);
  const std::optional<DecibelRange> colours = sharedDecibelRange(dirs);
  for (std::size_t i = 0; i < members.size(); ++i) {
    const Scene& s = (*scenes)[i];
    const RunResult& r = (*results)[i];
    plotSpectrum(out / members[i].stem, members[i].title, r.trend_slope, r.trend_intercept,
                 colours ? &*colours : nullptr);
    const double share = r.analysis_seconds / r.wall_seconds;
    csv << members[i].stem << ',' << s.birdCount() << ',' << s.simulation.duration << ','
        << s.simulation.settle_time << ',' << s.output.event_threshold << ',' << r.spectral_events
        << ',' << r.event_energy << ',' << r.low_band_energy << ',' << r.high_band_energy << ','
        << share << '\n';
    char line[512];
    std::snprintf(line, sizeof line,
                  "| %s | %lld | %d (> %.0f %%) | %.4g | %.4g | %.4g | %.1f %% |\n",
                  members[i].title.c_str(), static_cast<long long>(s.birdCount()),
                  r.spectral_events, 100 * s.output.event_threshold, r.event_energy,
                  r.low_band_energy, r.high_band_energy, 100 * share);
    md << line;
  }
  md << "\nPowers in (rad/s^2)^2: |X(f)|^2 of the Hann-windowed |angular acceleration| (N = "
     << (*scenes)[0].output.spectrum_window << "), summed over birds; bands are means per frame "
     << "after the settle time.\n";
  csv.close();
  md.close();
  std::ifstream in(out / "summary.md");
  std::printf("%s", std::string(std::istreambuf_iterator<char>(in), {}).c_str());
  if (colours) {
    std::printf("spectrograms: one colour range, %.0f to %.0f dB re 1 (rad/s^2)^2\n", colours->low,
                colours->high);
  } else {
    std::printf("spectrograms: no frame (each run is shorter than one window of %lld samples)\n",
                static_cast<long long>((*scenes)[0].output.spectrum_window));
  }
  std::printf("outputs: %s/{summary.csv, summary.md, waves-*/spectrogram.png, waves-*/se.png}\n",
              out.string().c_str());
  return 0;
}

}  // namespace flock2::cli
