#pragma once
namespace sprout {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace sprout
