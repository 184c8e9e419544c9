#include "output.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "sprout/input_error.hpp"

namespace sprout::cli {

void write_file_atomically(const std::string& file, const std::string& text) {
  const std::filesystem::path target(file);
  std::filesystem::path temp = target;
  temp += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("--out", "cannot write '" + file + "' (does its folder exist?)");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temp);
      throw InputError("--out", "cannot write '" + file + "' (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::filesystem::remove(temp);
    throw InputError("--out", "cannot write '" + file + "': " + ec.message());
  }
}

void emit_json(const nlohmann::json& document, const std::string& file) {
  const std::string text = document.dump(2) + "\n";
  if (file.empty() || file == "-") {
    std::cout << text;
  } else {
    write_file_atomically(file, text);
  }
}

}  // namespace sprout::cli
