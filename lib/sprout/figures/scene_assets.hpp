#pragma once
// The texts the 3-D page inlines, built into the library from files (cmake/embed_text.cmake):
// three.js and its OrbitControls from Debian's libjs-three, classic scripts rather than modules,
// which a browser does not load from file://; and the page's own script and style sheet
// (lib/sprout/figures/scene_page/).
#include <string>

namespace sprout {

const std::string& scene_three_js();           // three.min.js
const std::string& scene_orbit_controls_js();  // examples/js/controls/OrbitControls.js
const std::string& scene_page_js();            // scene_page/scene.js: builds and draws the scene
const std::string& scene_panel_js();           // scene_page/scene_panel.js: title, legend, tip
const std::string& scene_page_css();           // scene_page/scene.css

}  // namespace sprout
