#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "flock2/io/csv_reader.hpp"
#include "flock2/run/scene_run.hpp"

namespace flock2::cli {

bool runGnuplot(const std::filesystem::path& script, const std::string& text) {
  std::ofstream(script) << text;
  const std::string cmd = "gnuplot '" + script.string() + "' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr,
                 "warning: gnuplot failed or is missing (tools/setup.sh installs "
                 "gnuplot-nox); %s not drawn, the CSVs are complete\n",
                 script.string().c_str());
    return false;
  }
  return true;
}

std::optional<DecibelRange> sharedDecibelRange(const std::vector<std::filesystem::path>& run_dirs) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const std::filesystem::path& dir : run_dirs) {
    CsvReader in(dir / "spectrogram.csv");
    const int power = in.require("power_rad2ps4");
    std::vector<double> row;
    while (in.next(row)) {
      const double db = 10 * std::log10(row[std::size_t(power)] + 1e-30);
      lo = std::min(lo, db), hi = std::max(hi, db);
    }
  }
  if (!(lo <= hi)) return std::nullopt;
  return DecibelRange{10 * std::floor(lo / 10), 10 * std::ceil(hi / 10)};
}

bool plotSpectrum(const std::filesystem::path& dir, const std::string& title, double slope,
                  double intercept, const DecibelRange* colours) {
  const std::string d = dir.string();
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo size 1100,500 font ',11'\n"
     << "set output '" << d << "/spectrogram.png'\n"
     << "set title '" << title << ": spectrogram of |angular acceleration|, summed over birds'\n"
     << "set xlabel 'time [s]'\nset ylabel 'frequency [Hz]'\n"
     << "set cblabel 'power [dB re 1 (rad/s^2)^2]'\nset palette rgbformulae 33,13,10\n"
     << "set autoscale xfix\nset autoscale yfix\n";
  if (colours) gp << "set cbrange [" << colours->low << ":" << colours->high << "]\n";
  gp << "plot '" << d
     << "/spectrogram.csv' every ::1 using 1:2:(10*log10($3+1e-30)) with image notitle\n"
     << "reset\nset datafile separator ','\nset terminal pngcairo size 1100,450 font ',11'\n"
     << "set output '" << d << "/se.png'\nset grid\nset key top left\n"
     << "set title '" << title << ": spectral energy SE(t) below 50 Hz (eq. 33)'\n"
     << "set xlabel 'time [s]'\nset ylabel 'SE [(rad/s^2)^2]'\n"
     << "trend(x) = " << slope << " * x + " << intercept << "\n"
     << "plot '" << d
     << "/spectrum.csv' every ::1 using 1:2 with lines lc rgb '#1f77b4' title 'SE(t)', \\\n"
     << "     trend(x) with lines dt 2 lc rgb '#555555' title 'trend (fit after settling)', \\\n"
     << "     '" << d
     << "/events.csv' every ::1 using 1:2 with points pt 7 ps 1.2 lc rgb '#d62728' "
        "title 'spectral events'\n";
  return runGnuplot(dir / "spectrum.gp", gp.str());
}

bool plotWorld(const std::filesystem::path& dir, const std::string& title, bool obstacles,
               bool predators, const std::function<int(const std::string&)>& column) {
  const std::string d = dir.string(), series = "'" + d + "/series.csv' every ::1 using 1:";
  std::ostringstream gp;
  const int panels = int(obstacles) + 2 * int(predators);
  gp << "set datafile separator ','\nset terminal pngcairo size 1100," << 380 * panels
     << " font ',11'\nset output '" << d << "/world.png'\nset multiplot layout " << panels
     << ",1 title '" << title << "'\nset grid\nset key top left\nset xlabel 'time [s]'\n";
  if (obstacles) {
    gp << "set title 'obstacles'\nset ylabel 'collisions so far'\nset y2label 'closest bird [m]'\n"
       << "set y2tics\nset ytics nomirror\n"
       << "plot " << series << column("obstacle_collisions")
       << " with lines lw 2 lc rgb '#d62728' title 'obstacle collisions', \\\n     " << series
       << column("closest_obstacle_m")
       << " axes x1y2 with lines lc rgb '#1f77b4' title 'closest bird to an obstacle'\n"
       << "unset y2tics\nunset y2label\n";
  }
  if (predators) {
    gp << "set title 'predators'\nset ylabel 'distance [m]'\nset y2label 'fraction reacting, "
          "catches / 10'\nset y2tics\nset ytics nomirror\n"
       << "plot " << series << column("predator_distance_m")
       << " with lines lc rgb '#555555' title 'nearest predator to a bird', \\\n     " << series
       << column("reacting_fraction")
       << " axes x1y2 with lines lw 2 lc rgb '#ff7f0e' title 'birds reacting', \\\n     " << series
       << "($" << column("catches")
       << "/10) axes x1y2 with steps lw 2 lc rgb '#d62728' title 'catches / 10'\n"
       << "unset y2tics\nunset y2label\nset ytics mirror\n"
       << "set title 'turning by distance from the nearest predator (D = detection radius)'\n"
       << "set ylabel '|angular acceleration| [rad/s^2]'\nset logscale y\n"
       << "plot " << series << column("alpha_near_radps2")
       << " with lines lw 2 lc rgb '#d62728' title 'within D', \\\n     " << series
       << column("alpha_mid_radps2") << " with lines lc rgb '#ff7f0e' title 'D to 2D', \\\n     "
       << series << column("alpha_far_radps2") << " with lines lc rgb '#1f77b4' title 'beyond 2D'\n"
       << "unset logscale y\n";
  }
  gp << "unset multiplot\n";
  return runGnuplot(dir / "world.gp", gp.str());
}

bool plotSeries(const std::filesystem::path& dir, const std::string& title) {
  const std::vector<std::string>& names = seriesColumns();
  auto column = [&names](const char* name) {
    return int(std::find(names.begin(), names.end(), name) - names.begin()) + 1;
  };
  const std::string d = dir.string(), series = "'" + d + "/series.csv' every ::1 using 1:";
  std::ostringstream gp;
  gp << "set datafile separator ','\nset datafile missing 'NA'\n"
     << "set terminal pngcairo size 1000,900 font ',11' noenhanced\nset output '" << d
     << "/series.png'\nset multiplot layout 3,1 title '" << title << "'\nset grid\n"
     << "set key top right\nset xlabel 'time [s]'\n"
     << "set title 'order'\nset ylabel 'fraction'\nset yrange [0:1.05]\n"
     << "plot " << series << column("polarization")
     << " with lines lw 2 lc rgb '#1f77b4' title 'polarization', \\\n     " << series
     << column("largest_cluster_fraction")
     << " with lines lw 2 lc rgb '#ff7f0e' title 'largest cluster', \\\n     " << series
     << column("boundary_fraction") << " with lines lc rgb '#7f7f7f' title 'boundary birds'\n"
     << "set autoscale y\nset title 'spacing and size'\nset ylabel 'nearest neighbour [m]'\n"
     << "set y2label 'largest cluster extents [m]'\nset y2tics\nset ytics nomirror\n"
     << "plot " << series << column("mean_nn_distance_m")
     << " with lines lw 2 lc rgb '#2ca02c' title 'nearest neighbour', \\\n     " << series
     << column("extent1_m") << " axes x1y2 with lines lc rgb '#9467bd' title 'extent 1', \\\n     "
     << series << column("extent3_m")
     << " axes x1y2 with lines dt 2 lc rgb '#9467bd' title 'extent 3'\n"
     << "set title 'flight'\nset ylabel 'mean speed [m/s]'\nset y2label 'mean height [m]'\n"
     << "plot " << series << column("mean_speed_mps")
     << " with lines lw 2 lc rgb '#d62728' title 'mean speed', \\\n     " << series
     << column("mean_height_m") << " axes x1y2 with lines lc rgb '#8c564b' title 'mean height'\n"
     << "unset multiplot\n";
  return runGnuplot(dir / "series.gp", gp.str());
}

}  // namespace flock2::cli
