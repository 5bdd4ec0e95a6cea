// run: what `flock2 run` does, from Python: the folder cleared of an earlier run, the scene
// flown to its end with every output, the figures and the video.
#include <omp.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdio>

#include "bindings.hpp"
#include "run_folder.hpp"
#include "run_outputs.hpp"

namespace flock2::python {
namespace {

py::dict runIntoFolder(const Scene& scene, const std::string& title,
                       const std::filesystem::path& out, std::optional<int> threads,
                       double dbvt_margin) {
  RunOptions options;
  options.out_dir = out;
  options.threads = threads.value_or(omp_get_num_procs());
  options.dbvt_margin = dbvt_margin;
  if (options.threads < 1 || options.threads > 1024) {
    throw py::value_error("threads: expected a thread count from 1 to 1024, got " +
                          std::to_string(options.threads) + " (None uses all cores)");
  }
  {  // an output folder that cannot be written is found before the run, as by the CLI
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    const auto probe = out / ".flock2-write-test";
    std::FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
    if (!f) {
      throw py::value_error(out.string() + ": cannot write the output folder" +
                            (ec ? " (" + ec.message() + ")" : std::string()) +
                            "; pass out= with a writable folder");
    }
    std::fclose(f);
    std::filesystem::remove(probe, ec);
  }
  const int removed = cli::clearEarlierRun(out);
  SceneRun run(scene, options);
  try {
    stepReleasingGil(run, run.plannedSteps());
  } catch (py::error_already_set&) {  // Ctrl-C: the final state written, every file closed
    run.finish();
    throw;
  }
  const RunResult& result = run.finish();
  const cli::RunFolderFiles folder = cli::finishRunFolder(scene, title, out, result, false);
  py::dict d;
  d["files"] = folder.files;
  d["removed"] = removed;
  d["result"] = resultDict(result);
  return d;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("run", &runIntoFolder, py::arg("scene"), py::arg("title"), py::arg("out"),
        py::arg("threads") = py::none(), py::arg("dbvt_margin") = 0.5);
}

}  // namespace flock2::python
