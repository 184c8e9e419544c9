// The 3-D page: one HTML document holding three.js, the page's script and style, and the scene
// as JSON. Classic <script> elements only: a browser refuses modules from file://.
#include "sprout/figures/scene_html.hpp"

#include "sprout/figures/scene_assets.hpp"
#include "sprout/figures/svg_writer.hpp"

namespace sprout {
namespace {

// Inside <script>, "</script" ends the element and "<!--" changes how the rest is read: every
// "<" is written as the JSON escape \u003c, which JSON.parse reads back. ASCII only
// (dump's ensure_ascii), so U+2028 and other line separators are escaped too.
std::string script_safe_json(const nlohmann::json& scene) {
  const std::string text = scene.dump(-1, ' ', true);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

void add_script(std::string& page, const std::string& text) {
  page += "<script>\n";
  page += text;
  page += "\n</script>\n";
}

}  // namespace

std::string scene_html(const Objective& objective, const SceneData& data) {
  const nlohmann::json scene = scene_json(objective, data);  // refuses bad input: no page yet
  std::string page;
  page.reserve(scene_three_js().size() + (std::size_t{1} << 20));
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"generator\" content=\"sprout\">\n";
  // The SVG writer's XML escaping: every entity it writes is HTML's too.
  page += "<title>" + svg::escape(data.title) + "</title>\n<style>\n";
  page += scene_page_css();
  page += "</style>\n</head>\n<body>\n";
  page += "<canvas id=\"view\"></canvas>\n<div id=\"title\"></div>\n<div id=\"panel\"></div>\n";
  page += "<div id=\"tip\" hidden></div>\n<pre id=\"sprout-stats\" hidden></pre>\n";
  page += "<noscript>This page draws the plan with JavaScript and WebGL.</noscript>\n";
  add_script(page, scene_three_js());
  add_script(page, scene_orbit_controls_js());
  page += "<script id=\"sprout-scene\" type=\"application/json\">";
  page += script_safe_json(scene);
  page += "</script>\n";
  add_script(page, scene_panel_js());
  add_script(page, scene_page_js());
  page += "</body>\n</html>\n";
  return page;
}

}  // namespace sprout
