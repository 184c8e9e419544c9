// Bad-input catalogue, absurd sizes: each is refused before it can exhaust memory or time, with
// the limit named in the message (the limits are listed in docs/scenario-format.md).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "bad_input.hpp"

namespace {

using sprout::test::BadInput;
using sprout::test::check_scenario_catalogue;

// A scenario with `count` copies of a small threat far from the endpoints.
std::string many_threats(std::size_t count) {
  std::string text = R"({"threats": [)";
  text.reserve(text.size() + count * 40);
  for (std::size_t i = 0; i < count; ++i) {
    text += (i ? "," : "");
    text += R"({"center":[500,800,300],"radius":1})";
  }
  return text + "]}";
}

}  // namespace

TEST_CASE("bad input: absurd counts and sizes are refused naming the limit") {
  check_scenario_catalogue({
      {"10^7 samples",
       R"({"evaluation": {"samples": 10000000}})",
       {"evaluation.samples", "limit of samples"}},
      {"10 001 threats", many_threats(10001), {"threats", "limit of threats", "10001"}},
      // 35 MB of JSON: refused by its size before it is parsed (a parsed document costs ten
      // times its text).
      {"10^6 threats", many_threats(1000000), {"scenario", "16 MB", "limit of scenario files"}},
      {"threat_step 1e-9",
       R"({"evaluation": {"threat_step": 1e-9}})",
       {"evaluation.threat_step", "limit of threat_step"}},
      {"threat_step 0.5 over a 1000 km box",
       R"({"bounds": {"x": [0, 1e6], "y": [0, 1e6]}, "evaluation": {"threat_step": 0.5}})",
       {"evaluation.threat_step", "limit of 1e+06 check nodes"}},
      {"a box of 1e308 m",
       R"({"bounds": {"x": [-1e308, 1e308]}})",
       {"evaluation.threat_step", "limit of 1e+06 check nodes"}},
      {"a terrain cell of 1e-6 m",
       R"({"terrain": {"type": "synthetic", "cell_size": 1e-6}})",
       {"terrain.cell_size", "limit of 50 million nodes"}},
      {"10 000 hills on a fine grid",
       R"({"terrain": {"type": "synthetic", "cell_size": 0.5, "hills": 10000}})",
       {"terrain.hills", "limit of 2e+09"}},
      {"20 000 hills",
       R"({"terrain": {"type": "synthetic", "hills": 20000}})",
       {"terrain.hills", "between 1 and 10000"}},
      // 2 x 20 million nodes: each hill's profile along x alone would take 160 MB.
      {"hills over a 100 000 km strip",
       R"({"bounds": {"x": [0, 1e8], "y": [0, 5]}, "evaluation": {"threat_step": 1000},
           "terrain": {"type": "synthetic", "cell_size": 5}})",
       {"terrain.hills", "limit of 2.5e+07"}},
  });
}
