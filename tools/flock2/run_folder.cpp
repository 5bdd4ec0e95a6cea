#include "run_folder.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "plots.hpp"
#include "run_outputs.hpp"

namespace flock2::cli {
namespace {

// frames/ -> video.mp4 with ffmpeg (H.264, yuv420p, so every player shows it), if installed.
void makeVideo(const std::filesystem::path& dir, double fps) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::printf(
        "video: ffmpeg is not installed; the frames are in %s/frames (tools/setup.sh "
        "installs ffmpeg)\n",
        dir.string().c_str());
    return;
  }
  char command[2048];
  std::snprintf(command, sizeof command,
                "ffmpeg -y -loglevel error -framerate %.6g -i '%s/frames/frame_%%05d.png' "
                "-c:v libx264 -pix_fmt yuv420p -crf 20 -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' "
                "'%s/video.mp4.partial.mp4' && mv '%s/video.mp4.partial.mp4' '%s/video.mp4'",
                fps, dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str());
  if (std::system(command) == 0) {
    std::printf("video: %s\n", (dir / "video.mp4").string().c_str());
  } else {
    std::fprintf(stderr, "warning: ffmpeg failed; the frames are in %s/frames\n", dir.c_str());
  }
}

}  // namespace

RunFolderFiles finishRunFolder(const Scene& scene, const std::string& title,
                               const std::filesystem::path& dir, const RunResult& result,
                               bool still) {
  if (scene.output.spectrum) {
    plotSpectrum(dir, title, result.trend_slope, result.trend_intercept);
  }
  if (result.frames > 0) makeVideo(dir, scene.render.fps);
  const bool obstacles = !scene.obstacles.empty(), predators = !scene.predators.empty();
  if (obstacles || predators) {
    std::vector<std::string> columns = seriesColumns();
    const auto world = worldSeriesColumns(scene);
    columns.insert(columns.end(), world.begin(), world.end());
    plotWorld(dir, title, obstacles, predators, [&](const std::string& name) {
      return int(std::find(columns.begin(), columns.end(), name) - columns.begin()) + 1;
    });
  }
  RunFolderFiles out;
  out.series_png = plotSeries(dir, title);
  for (const std::string& f : runOutputFiles(scene, still)) {
    if (f == "series.png" && !out.series_png) continue;
    if ((f == "video.mp4" || f.rfind("checkpoint", 0) == 0) && !std::filesystem::exists(dir / f))
      continue;
    out.files.push_back(f);
  }
  return out;
}

}  // namespace flock2::cli
