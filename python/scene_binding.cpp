// The 3-D page from Python: sprout.scene_html(problem, paths) for any paths, and what
// sprout.plan(html=FILE) writes (the page `sprout plan --html` writes).
#include <pybind11/stl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/figures/scene_html.hpp"
#include "sprout/figures/scene_plan.hpp"

namespace sprout::python {
namespace {

// {label: (n, 3) array} in the dict's order, or a list of arrays labelled "path 1", "path 2".
std::vector<ScenePath> scene_paths(const py::object& paths) {
  std::vector<ScenePath> out;
  auto add = [&out](const std::string& label, const py::handle& points) {
    const bool first = out.empty();
    out.push_back(
        {label, first ? "path" : "candidate", to_waypoints(points.cast<Array>(), "paths"), true});
  };
  if (py::isinstance<py::dict>(paths)) {
    for (const auto& [label, points] : paths.cast<py::dict>()) {
      add(py::cast<std::string>(py::str(label)), points);
    }
  } else if (!paths.is_none()) {
    for (const auto& points : paths) add("path " + std::to_string(out.size() + 1), points);
  }
  return out;
}

}  // namespace

void check_scene_file(const std::string& file) {
  const auto folder = std::filesystem::absolute(file).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw InputError(
        "html", "cannot write '" + file + "': the folder '" + folder.string() + "' does not exist");
  }
}

void write_scene_file(const std::string& file, const std::string& page) {
  // Through a temporary sibling, renamed into place: never a partial page.
  const std::string temp = file + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << page;
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      throw InputError("html", "cannot write '" + file + "' (does its folder exist?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw InputError("html", "cannot write '" + file + "': " + ec.message());
  }
}

void write_plan_scene(const std::string& file, const Objective& objective, const PlanResult& result,
                      const std::string& method) {
  const std::string title = "sprout plan: " + objective.scenario().name + " (" + method + ")";
  write_scene_file(file, scene_html(objective, plan_scene(result, title, method)));
}

void bind_scene(py::module_& m) {
  m.def(
      "scene_html",
      [](const py::object& problem, const py::object& paths, const std::string& title,
         const std::optional<std::string>& file) {
        const auto objective = objective_of(problem);
        SceneData data;
        data.title = title;
        data.paths = scene_paths(paths);
        const std::string page = scene_html(*objective, data);
        if (file) write_scene_file(*file, page);
        return page;
      },
      py::arg("problem"), py::arg("paths") = py::none(), py::arg("title") = "sprout",
      py::arg("file") = py::none(),
      "The 3-D page of a Scenario or Objective with these paths ({label: (n, 3) array} or a "
      "list of arrays; the first is the one the title's Z is of): one self-contained HTML "
      "document, returned and, with file, written there (docs/python.md)");
}

}  // namespace sprout::python
