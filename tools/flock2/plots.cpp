#include "plots.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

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

bool plotSpectrum(const std::filesystem::path& dir, const std::string& title, double slope,
                  double intercept) {
  const std::string d = dir.string();
  std::ostringstream gp;
  gp << "set datafile separator ','\nset terminal pngcairo size 1100,500 font ',11'\n"
     << "set output '" << d << "/spectrogram.png'\n"
     << "set title '" << title << ": spectrogram of |angular acceleration|, summed over birds'\n"
     << "set xlabel 'time [s]'\nset ylabel 'frequency [Hz]'\n"
     << "set cblabel 'power [dB re 1 (rad/s^2)^2]'\nset palette rgbformulae 33,13,10\n"
     << "set autoscale xfix\nset autoscale yfix\n"
     << "plot '" << d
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

}  // namespace flock2::cli
