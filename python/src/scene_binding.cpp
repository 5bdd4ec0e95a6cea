// Scenes: loaded from a file or text with overrides, as the command line loads them.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "flock2/scene/scene_loader.hpp"

namespace flock2::python {

void bindScene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "A loaded, checked scene (flock2.Scene documents it).")
      .def_readonly("source", &Scene::source)
      .def_readonly("overrides", &Scene::overrides)
      .def_readonly("warnings", &Scene::warnings)
      .def_property_readonly("bird_count", &Scene::birdCount)
      .def_property_readonly("dt", [](const Scene& s) { return s.simulation.dt; })
      .def_property_readonly("duration", [](const Scene& s) { return s.simulation.duration; })
      .def_property_readonly("settle_time", [](const Scene& s) { return s.simulation.settle_time; })
      .def_property_readonly("seed", [](const Scene& s) { return s.simulation.seed; })
      .def_property_readonly("flock_counts",
                             [](const Scene& s) {
                               std::vector<std::int64_t> counts;
                               for (const FlockSpawn& f : s.flocks) counts.push_back(f.count);
                               return counts;
                             })
      .def_property_readonly("resolved", &resolvedSceneToml);
  m.def(
      "load_scene",
      [](const std::filesystem::path& path, const std::vector<std::string>& overrides) {
        return loadScene(path, overrides);
      },
      py::arg("path"), py::arg("overrides"));
  m.def(
      "parse_scene",
      [](const std::string& text, const std::string& name,
         const std::vector<std::string>& overrides) { return parseScene(text, name, overrides); },
      py::arg("text"), py::arg("name"), py::arg("overrides"));
}

}  // namespace flock2::python
