#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/scene_handle.h"
#include "scene/resolved_scene.h"
#include "scene/scene_loader.h"

namespace spp::python {
namespace {

using OverrideList = std::vector<std::pair<std::string, std::string>>;

// Each (key, TOML value) checked as `--set key=value` is.
std::vector<scene::Override> overridesOf(const OverrideList& list) {
  std::vector<scene::Override> out;
  for (const auto& [key, value] : list) out.push_back(scene::parseOverride(key + "=" + value));
  return out;
}

}  // namespace

SceneHandle makeScene(const std::string& path, std::vector<scene::Override> overrides) {
  SceneHandle h{.path = path, .overrides = std::move(overrides), .scene = {}};
  h.scene =
      h.fromFile() ? scene::loadScene(path, h.overrides) : scene::parseScene("", path, h.overrides);
  return h;
}

SceneHandle withOverrides(const SceneHandle& base, const std::vector<scene::Override>& more) {
  std::vector<scene::Override> all = base.overrides;
  all.insert(all.end(), more.begin(), more.end());
  return makeScene(base.path, std::move(all));
}

void bindScene(py::module_& m) {
  py::class_<SceneHandle>(m, "SceneData", "A validated scene (the compiled half of spp.Scene)")
      .def_property_readonly("path", [](const SceneHandle& h) { return h.path; })
      .def_property_readonly("from_file", &SceneHandle::fromFile)
      .def_property_readonly("title", [](const SceneHandle& h) { return h.scene.title; })
      .def_property_readonly("overrides",
                             [](const SceneHandle& h) {
                               OverrideList out;
                               for (const auto& o : h.overrides) out.emplace_back(o.key, o.value);
                               return out;
                             })
      .def(
          "replace",
          [](const SceneHandle& h, const OverrideList& more) {
            return withOverrides(h, overridesOf(more));
          },
          py::arg("overrides"))
      .def("to_toml", [](const SceneHandle& h) { return scene::resolvedSceneToml(h.scene); })
      .def("to_json", [](const SceneHandle& h) { return scene::resolvedSceneJson(h.scene); });
  m.def(
      "load_scene",
      [](const std::string& path, const OverrideList& overrides) {
        if (path == SceneHandle::kNoFile)
          throw scene::InputError({.origin = path}, "", "not a file name");
        return makeScene(path, overridesOf(overrides));
      },
      py::arg("path"), py::arg("overrides"));
  m.def(
      "scene_from_overrides",
      [](const OverrideList& overrides) {
        return makeScene(SceneHandle::kNoFile, overridesOf(overrides));
      },
      py::arg("overrides"));
}

}  // namespace spp::python
