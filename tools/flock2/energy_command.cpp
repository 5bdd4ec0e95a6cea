#include "energy_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plots.hpp"
#include "scene_set.hpp"

namespace flock2::cli {
namespace {

namespace fs = std::filesystem;

// One column of the table: a scene and the paper's values for it (Table 1; NaN where none).
struct Column {
  const char* scene;  // file stem under the scenes folder
  const char* title;
  double paper[6];  // P_lift, P_drag, P_accel, P_turn, P_mech, speed
};

const Column kColumns[] = {
    {"energy-flock2",
     "Flock2, torque-driven (this project)",
     {7.80, 2.62, 0.0035, 0.00008, 10.42, 10.02}},
    {"energy-kinematic",
     "Flock2, kinematic comparison mode",
     {7.80, 2.62, 0.0035, 0.00008, 10.42, 10.02}},
    {"energy-reynolds", "Reynolds", {8.30, 2.51, 0.0020, 0.0320, 10.84, 10.18}},
};

struct Row {
  const char* name;
  const char* unit;
  double PowerTerms::*field;
};
const Row kRows[] = {
    {"P_lift", "W", &PowerTerms::lift},
    {"P_drag", "W", &PowerTerms::drag},
    {"P_accel", "W", &PowerTerms::accel},
    {"P_turn", "W", &PowerTerms::turn},
    {"P_mech", "W", &PowerTerms::mech},
    {"Ave. speed", "m/s", &PowerTerms::speed},
    {"thrust work F.v", "W", &PowerTerms::thrust_work},
    {"social force work F.v", "W", &PowerTerms::social_work},
    {"drag work F.v", "W", &PowerTerms::drag_work},
    {"lift work F.v", "W", &PowerTerms::lift_work},
    {"gravity work F.v", "W", &PowerTerms::gravity_work},
    {"speed-band force work", "W", &PowerTerms::speed_band_work},
    {"induced power of turning", "W", &PowerTerms::induced_turn},
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

void writePlots(const fs::path& out) {
  const fs::path script = out / "figures.gp";
  std::ostringstream gp;
  const std::string d = out.string();
  gp << "set datafile separator ','\nset terminal pngcairo size 1000,700 font ',11'\n"
     << "set key top left\nset grid\n"
     << "set output '" << d << "/fig5_pmech_vs_speed.png'\n"
     << "set title 'Mechanical power per bird (paper Fig. 5), mean over the 20 s window'\n"
     << "set xlabel 'speed [m/s]'\nset ylabel 'P_{mech} [W]'\n"
     << "plot '" << d
     << "/energy-flock2/energy_birds.csv' every ::1 using 7:6 with points pt 7 ps 0.25 lc rgb "
        "'#1f77b4' title 'Flock2 torque', \\\n"
     << "     '" << d
     << "/energy-kinematic/energy_birds.csv' every ::1 using 7:6 with points pt 7 ps 0.25 lc rgb "
        "'#2ca02c' title 'Flock2 kinematic', \\\n"
     << "     '" << d
     << "/energy-reynolds/energy_birds.csv' every ::1 using 7:6 with points pt 7 ps 0.25 lc rgb "
        "'#d62728' title 'Reynolds'\n"
     << "set output '" << d << "/fig6_pturn_vs_speed.png'\n"
     << "set multiplot layout 3,1 title 'Turning power per bird (paper Fig. 6): the paper''s "
        "P_{turn} (points) and the induced power of turning (crosses)'\n"
     << "set ylabel 'power [W]'\n";
  const char* names[] = {"energy-flock2", "energy-kinematic", "energy-reynolds"};
  const char* titles[] = {"Flock2 torque", "Flock2 kinematic", "Reynolds"};
  for (int i = 0; i < 3; ++i) {
    gp << "set title '" << titles[i] << "'\n"
       << "plot '" << d << "/" << names[i]
       << "/energy_birds.csv' every ::1 using 7:5 with points pt 7 ps 0.3 lc rgb '#d62728' title "
          "'P_{turn} (eq. 29)', \\\n"
       << "     '' every ::1 using 7:13 with points pt 1 ps 0.4 lc rgb '#1f77b4' title 'induced "
          "power of turning'\n";
  }
  gp << "unset multiplot\n";
  runGnuplot(script, gp.str());
}

}  // namespace

int runEnergy(const EnergyOptions& o) {
  std::vector<SetMember> members;
  for (const Column& c : kColumns) members.push_back({c.scene, c.title});
  const auto scenes = loadSet(o.scenes, members, o.sets, "output.energy=true");
  if (!scenes) return 2;
  const auto results = runSet(*scenes, members, o.out, o.threads, o.quiet);
  if (!results) return 1;
  std::vector<PowerTerms> means;
  for (const RunResult& r : *results) means.push_back(r.energy);
  const fs::path out(o.out);
  // table.csv and table.md
  std::ofstream csv(out / "table.csv"), md(out / "table.md");
  csv << "quantity,unit,flock2_torque,flock2_kinematic,reynolds,paper_flock2,paper_reynolds\n";
  md << "| quantity | unit | Flock2 torque (ours) | Flock2 kinematic | Reynolds | paper F2 | paper "
        "REY |\n"
     << "|---|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t r = 0; r < std::size(kRows); ++r) {
    const Row& row = kRows[r];
    csv << '"' << row.name << "\"," << row.unit;
    md << "| " << row.name << " | " << row.unit;
    for (const PowerTerms& m : means) {
      csv << ',' << m.*row.field;
      md << " | " << num(m.*row.field);
    }
    const bool paper = r < 6;
    csv << ',' << (paper ? num(kColumns[0].paper[r]) : "") << ','
        << (paper ? num(kColumns[2].paper[r]) : "") << '\n';
    md << " | " << (paper ? num(kColumns[0].paper[r]) : "–") << " | "
       << (paper ? num(kColumns[2].paper[r]) : "–") << " |\n";
  }
  md << "\n"
     << (*scenes)[0].birdCount() << " birds per model; means over birds of each bird's mean over ("
     << (*scenes)[0].simulation.settle_time << ", " << (*scenes)[0].simulation.duration
     << "] s. Paper: Table 1 (its Flock2 figure comes from the author's program, whose steering "
        "is kinematic).\n";
  csv.close();
  md.close();
  writePlots(out);
  std::printf("%s",
              [&] {
                std::ifstream in(out / "table.md");
                return std::string(std::istreambuf_iterator<char>(in), {});
              }()
                  .c_str());
  std::printf(
      "outputs: %s/{table.csv, table.md, fig5_pmech_vs_speed.png, fig6_pturn_vs_speed.png}\n",
      out.string().c_str());
  return 0;
}

}  // namespace flock2::cli
