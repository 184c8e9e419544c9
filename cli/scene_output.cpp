#include "scene_output.hpp"

#include "sprout/base/input_error.hpp"

namespace sprout::cli {

OutputFile scene_output(const std::string& file, const Objective& objective,
                        const SceneData& data) {
  try {
    return {"--html", file, scene_html(objective, data)};
  } catch (const InputError& e) {
    throw InputError("--html", e.what());
  }
}

}  // namespace sprout::cli
