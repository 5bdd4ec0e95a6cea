#pragma once
// Checks and messages the subcommands share: thread counts, a scene path swallowed by --set,
// the loader's warnings.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "flock2/scene/scene.hpp"

namespace flock2::cli {

/// --threads N: a whole number from 1 to 1024, with a message that says how to get all cores.
CLI::Validator threadCount();

/// A number > 0 (CLI11's PositiveNumber prints its range up to the largest double).
CLI::Validator positiveNumber();

/// A number >= 0.
CLI::Validator nonNegativeNumber();

/// Whether the scene positional is missing because a multi-value --set took it (flock2 run --set
/// a=1 scenes/quick.toml). If so, prints one error naming the fix and returns true.
bool sceneTakenBySet(const std::string& command, const std::string& scene,
                     const std::vector<std::string>& sets);

/// Prints the loader's warnings of `scene`, one "warning: " line each, to stderr.
void printSceneWarnings(const Scene& scene);

/// Rewrites a loader message about an override the command line synthesised ("--set
/// render.width: ...") to name the option the user typed ("--size 20000x100: ...").
std::string nameTypedOption(const std::string& message,
                            const std::vector<std::pair<std::string, std::string>>& synthesised);

}  // namespace flock2::cli
