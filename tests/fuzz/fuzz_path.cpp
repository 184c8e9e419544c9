// libFuzzer target: see fuzz_inputs.hpp (path_input) and docs/reliability.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sprout::fuzz::path_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
