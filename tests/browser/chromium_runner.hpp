#pragma once
// Opening a page of sprout's in a real browser: Debian's chromium, headless, WebGL on the CPU
// (SwiftShader), started and stopped for each page, with a fresh profile and no network (every
// host name but localhost resolves to nothing). One run gives both the DOM after the page's
// script has run (--dump-dom, where the page publishes what it drew) and a screenshot.
#include <doctest/doctest.h>
#include <gdal_priv.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "cli_runner.hpp"

namespace sprout::test {

// The exit code CTest reads as "skipped" (SKIP_RETURN_CODE in tests/CMakeLists.txt).
constexpr int kSkippedExitCode = 77;

// SPROUT_CHROMIUM when set (none when it names no program), else `chromium` on the PATH.
inline std::optional<std::string> find_chromium() {
  if (const char* named = std::getenv("SPROUT_CHROMIUM"); named && *named) {
    if (::access(named, X_OK) == 0) return std::string(named);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const auto candidate = std::filesystem::path(dirs.substr(at, end - at)) / "chromium";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    at = end + 1;
  }
  return std::nullopt;
}

// Ends the test binary as skipped: a missing browser must not pass silently, nor fail a
// machine that cannot have one.
[[noreturn]] inline void skip_test(const std::string& why) {
  std::cout << "SKIPPED: " << why << std::endl;
  std::exit(kSkippedExitCode);
}

inline std::string chromium_or_skip() {
  const auto chromium = find_chromium();
  if (!chromium) skip_test("chromium is not installed (scripts/setup installs it)");
  return *chromium;
}

struct BrowserRun {
  int status = -1;
  std::string dom, err;
  double seconds = 0;    // the browser's whole run, start to exit
  nlohmann::json stats;  // what the page published in #sprout-stats (null when none)
};

inline std::string unescaped_html(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    bool replaced = false;
    for (const auto& [entity, c] : std::array<std::pair<const char*, char>, 4>{
             {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}}}) {
      const std::string e = entity;
      if (text.compare(i, e.size(), e) == 0) {
        out += c;
        i += e.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i];
  }
  return out;
}

// The text of <pre id="sprout-stats"> in a dumped DOM, parsed; null when it is absent or empty.
inline nlohmann::json published_stats(const std::string& dom) {
  const std::size_t tag = dom.find("id=\"sprout-stats\"");
  if (tag == std::string::npos) return nullptr;
  const std::size_t open = dom.find('>', tag), close = dom.find("</pre>", tag);
  if (open == std::string::npos || close == std::string::npos || close <= open + 1) return nullptr;
  return nlohmann::json::parse(unescaped_html(dom.substr(open + 1, close - open - 1)), nullptr,
                               false);
}

// The page draws a fixed view (page.html?view=WxH) inside a taller window: headless chromium's
// window is 1280 x 800 for the screenshot but smaller while the page loads, and a view that
// followed the window would move between what the page publishes and what the screenshot shows.
inline constexpr int kViewWidth = 1280, kViewHeight = 640;
inline constexpr int kWindowWidth = 1280, kWindowHeight = 800;

inline BrowserRun open_in_chromium(const std::string& chromium, const std::filesystem::path& page,
                                   const std::filesystem::path& screenshot, const TempDir& dir) {
  const std::string flags =
      " --headless --no-sandbox --enable-unsafe-swiftshader --use-gl=angle"
      " --use-angle=swiftshader --no-first-run --no-default-browser-check --disable-extensions"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --disable-default-apps --disable-crash-reporter --mute-audio --hide-scrollbars"
      " '--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE localhost'"
      " --window-size=" +
      std::to_string(kWindowWidth) + "," + std::to_string(kWindowHeight) +
      " --virtual-time-budget=5000";
  const auto dom = dir.file("dom.html"), err = dir.file("chromium-stderr.txt");
  // `timeout`: a browser that hangs ends the test, not the suite.
  const std::string command =
      "timeout 120 " + quoted(chromium) + flags +
      " --user-data-dir=" + quoted(dir.file("profile").string()) +
      " --screenshot=" + quoted(screenshot.string()) + " --dump-dom " +
      quoted("file://" + std::filesystem::absolute(page).string() +
             "?view=" + std::to_string(kViewWidth) + "x" + std::to_string(kViewHeight)) +
      " >" + quoted(dom.string()) + " 2>" + quoted(err.string()) + " </dev/null";
  BrowserRun run;
  const auto started = std::chrono::steady_clock::now();
  run.status = std::system(command.c_str());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  run.dom = read_text(dom);
  run.err = read_text(err);
  run.stats = published_stats(run.dom);
  return run;
}

// The screenshot's colour at pixel (x, y), read with GDAL's PNG driver.
inline std::array<int, 3> screenshot_pixel(const std::filesystem::path& png, int x, int y) {
  GDALAllRegister();
  GDALDataset* image = static_cast<GDALDataset*>(GDALOpen(png.c_str(), GA_ReadOnly));
  REQUIRE_MESSAGE(image != nullptr, "cannot read the screenshot " << png);
  std::array<int, 3> rgb{-1, -1, -1};
  if (image->GetRasterCount() >= 3 && x >= 0 && y >= 0 && x < image->GetRasterXSize() &&
      y < image->GetRasterYSize()) {
    for (int band = 0; band < 3; ++band) {
      unsigned char v = 0;
      if (image->GetRasterBand(band + 1)->RasterIO(GF_Read, x, y, 1, 1, &v, 1, 1, GDT_Byte, 0, 0,
                                                   nullptr) == CE_None) {
        rgb[band] = v;
      }
    }
  }
  GDALClose(image);
  return rgb;
}

}  // namespace sprout::test
