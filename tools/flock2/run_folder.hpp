#pragma once
// What `flock2 run` does in its output folder after the run: the figures (gnuplot) and the video
// (ffmpeg). Shared by the command line and the Python module's flock2.run(), so both leave the
// same files.

#include <filesystem>
#include <string>
#include <vector>

#include "flock2/run/scene_run.hpp"
#include "flock2/scene/scene.hpp"

namespace flock2::cli {

/// The files a finished run left in its folder.
struct RunFolderFiles {
  std::vector<std::string> files;  ///< runOutputFiles() order, only those that are there
  bool series_png = false;         ///< series.png was drawn
};

/// After a run of `scene` into `dir` that was not interrupted: spectrogram.png and se.png
/// (output.spectrum), world.png (obstacles or predators), series.png, and video.mp4 from the
/// frames (output.render, when ffmpeg is installed). `title` names the scene in the figures (the
/// scene path as given). `still`: the run was a `flock2 render --frame`. Prints the video line
/// and gnuplot's or ffmpeg's warnings; figures a missing program cannot draw are left out.
RunFolderFiles finishRunFolder(const Scene& scene, const std::string& title,
                               const std::filesystem::path& dir, const RunResult& result,
                               bool still);

}  // namespace flock2::cli
