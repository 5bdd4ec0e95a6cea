#include "cli_checks.hpp"

#include <cstdio>
#include <cstdlib>

namespace flock2::cli {

CLI::Validator threadCount() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const long n = std::strtol(text.c_str(), &end, 10);
        if (end == text.c_str() || *end || n < 1 || n > 1024) {
          return "expected a thread count from 1 to 1024, got " + text +
                 " (leave --threads out to use all cores)";
        }
        return {};
      },
      "1..1024");
}

namespace {

CLI::Validator numberAbove(double lower, bool inclusive) {
  return CLI::Validator(
      [lower, inclusive](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end || !(inclusive ? v >= lower : v > lower)) {
          return std::string("expected a number ") + (inclusive ? ">= " : "> ") +
                 (lower == 0 ? "0" : std::to_string(lower)) + ", got " + text;
        }
        return {};
      },
      inclusive ? "NUMBER>=0" : "NUMBER>0");
}

}  // namespace

CLI::Validator positiveNumber() {
  return numberAbove(0, false);
}

CLI::Validator nonNegativeNumber() {
  return numberAbove(0, true);
}

bool sceneTakenBySet(const std::string& command, const std::string& scene,
                     const std::vector<std::string>& sets) {
  if (!scene.empty()) return false;
  for (const std::string& s : sets) {
    if (s.find('=') != std::string::npos) continue;
    std::fprintf(stderr,
                 "error: --set took \"%s\" as an override (it has no '='), so no scene was "
                 "given; put the scene file before --set: flock2 %s %s --set ...\n",
                 s.c_str(), command.c_str(), s.c_str());
    return true;
  }
  std::fprintf(stderr, "error: no scene file given: flock2 %s SCENE.toml (see flock2 %s --help)\n",
               command.c_str(), command.c_str());
  return true;
}

void printSceneWarnings(const Scene& scene) {
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

std::string nameTypedOption(const std::string& message,
                            const std::vector<std::pair<std::string, std::string>>& synthesised) {
  for (const auto& [key, typed] : synthesised) {
    const std::string prefix = "--set " + key + ":";
    if (message.rfind(prefix, 0) == 0) return typed + ":" + message.substr(prefix.size());
  }
  return message;
}

}  // namespace flock2::cli
