// flock2: the command-line front end. Subcommands grow with the issues; `demo` flies a few
// birds through scripted turns.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "demo.hpp"
#include "flock2/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"flock2: the Flock2 orientation-based flocking model (Hoetzlein 2024) on Bullet"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string("flock2 ") + flock2::kVersion);

  flock2::cli::DemoOptions demo;
  CLI::App* demo_cmd = app.add_subcommand("demo", "Fly a few birds through scripted turns and "
                                                  "print speed, height, bank and power");
  demo_cmd->add_option("--duration", demo.duration, "Simulated time [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  demo_cmd->add_option("--dt", demo.dt, "Substep length [s]")
      ->check(CLI::Range(1e-4, 0.05))
      ->capture_default_str();
  demo_cmd->add_option("--every", demo.every, "Table row interval [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (*demo_cmd) return flock2::cli::runDemo(demo);
  std::printf("%s", app.help().c_str());
  return 0;
}
