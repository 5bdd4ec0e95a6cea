// The frequency analysis (paper section 3.2): |alpha_i| of every bird every step into the STFT;
// spectrum.csv (SE and bands per frame), spectrogram.csv (every bin of every frame) and, at the
// end, events.csv (spectral events from settle_time on).
#include <chrono>

#include "flock2/analysis/spectrum.hpp"
#include "flock2/io/csv_writer.hpp"
#include "run_outputs.hpp"

namespace flock2 {
namespace {

SpectrumParams spectrumParams(const Scene& scene) {
  SpectrumParams p;
  p.window = int(scene.output.spectrum_window);
  p.hop = int(scene.output.spectrum_hop);
  return p;
}

class SpectrumOutput final : public RunOutput {
 public:
  explicit SpectrumOutput(const RunContext& run)
      : spectrum_(run.flock.size(), 1.0 / run.dt, spectrumParams(run.scene), run.options.threads),
        samples_(run.flock.size()),
        frames_csv_(run.options.out_dir / "spectrum.csv",
                    {"time_s", "se_rad2ps4", "low_band_rad2ps4", "high_band_rad2ps4"},
                    run.resumeAt("spectrum.csv")),
        bins_csv_(run.options.out_dir / "spectrogram.csv",
                  {"time_s", "frequency_hz", "power_rad2ps4"}, run.resumeAt("spectrogram.csv")) {}

  void afterStep(const RunContext& run, long step) override {
    if (step == 0) return;  // no substep yet: no angular acceleration
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < samples_.size(); ++i)
      samples_[i] = run.flock.telemetry(i).angular_acceleration.norm();
    if (spectrum_.add(samples_, step * run.dt, run.options.threads)) {
      const SpectrumFrame& f = spectrum_.frames().back();
      frames_csv_.row({f.time, f.se, f.low, f.high});
      const auto power = spectrum_.lastPower();
      for (std::size_t k = 0; k < power.size(); ++k)
        bins_csv_.row({f.time, k * spectrum_.binHz(), power[k]});
    }
    run.result->analysis_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void flush() override {
    frames_csv_.flush();
    bins_csv_.flush();
  }
  void saveState(StateWriter& out) const override { spectrum_.saveState(out); }
  void loadState(StateReader& in) override { spectrum_.loadState(in); }
  void finish(const RunContext& run) override {
    flush();
    const Scene& scene = run.scene;
    RunResult& result = *run.result;
    const SpectralEvents found = findSpectralEvents(
        spectrum_.frames(), scene.simulation.settle_time, scene.output.event_threshold);
    result.trend_slope = found.slope;
    result.trend_intercept = found.intercept;
    CsvWriter out(run.options.out_dir / "events.csv",
                  {"time_s", "se_rad2ps4", "deviation_percent"});
    for (const SpectralEvent& e : found.events) {
      out.row({e.time, e.se, 100 * e.deviation});
      result.event_energy += e.se / double(found.events.size());
    }
    result.spectral_events = int(found.events.size());
    long frames = 0;
    for (const SpectrumFrame& f : spectrum_.frames()) {
      if (f.time < scene.simulation.settle_time) continue;
      result.low_band_energy += f.low, result.high_band_energy += f.high, ++frames;
    }
    if (frames) result.low_band_energy /= double(frames), result.high_band_energy /= double(frames);
  }

 private:
  FlockSpectrum spectrum_;
  std::vector<double> samples_;
  CsvWriter frames_csv_, bins_csv_;
};

}  // namespace

std::unique_ptr<RunOutput> makeSpectrumOutput(const RunContext& run) {
  return std::make_unique<SpectrumOutput>(run);
}

}  // namespace flock2
