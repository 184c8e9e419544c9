#include "output.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "sprout/base/input_error.hpp"

namespace sprout::cli {
namespace {

namespace fs = std::filesystem;

fs::path temporary_for(const OutputFile& f) {
  fs::path temp(f.path);
  temp += ".tmp-" + std::to_string(::getpid());
  return temp;
}

void remove_quietly(const fs::path& file) {
  std::error_code ignored;
  fs::remove(file, ignored);
}

void write_temporary(const OutputFile& f, const fs::path& temp) {
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(f.option, "cannot write '" + f.path + "' (does its folder exist?)");
  out << f.text;
  out.flush();
  if (!out) {
    out.close();
    remove_quietly(temp);
    throw InputError(f.option, "cannot write '" + f.path + "' (disk full?)");
  }
}

// A device or pipe (/dev/stdout, /dev/null, a FIFO) is written in place: renaming a temporary
// file over it would replace the device itself.
bool is_special_file(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  return !ec && fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status);
}

// "-" names stdout, for every file option alike (--out -, --csv -, ...).
bool is_stdout(const OutputFile& f) {
  return f.path == "-";
}

void write_in_place(const OutputFile& f) {
  std::ofstream out(f.path, std::ios::binary);
  out << f.text;
  out.flush();
  if (!out) throw InputError(f.option, "cannot write '" + f.path + "'");
}

}  // namespace

void check_output_paths(const std::vector<OutputFile>& files) {
  std::set<fs::path> seen;
  const OutputFile* on_stdout = nullptr;
  for (const auto& f : files) {
    if (f.path == "-" && on_stdout) {
      throw InputError(f.option, "'-' is stdout, which already holds " +
                                     (on_stdout->option == "--out"
                                          ? std::string("the result JSON (move it with --out FILE)")
                                          : "what " + on_stdout->option + " writes"));
    }
    if (f.path == "-") on_stdout = &f;
    if (f.path.empty() || f.path == "-") continue;
    const fs::path path = fs::absolute(f.path).lexically_normal();
    if (!seen.insert(path).second) {
      throw InputError(f.option, "'" + f.path + "' is also named by another output option");
    }
    const fs::path folder = path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
      throw InputError(f.option, "cannot write '" + f.path + "': the folder '" + folder.string() +
                                     "' does not exist");
    }
    if (fs::is_directory(path, ec)) {
      throw InputError(f.option, "'" + f.path + "' is a folder, not a file");
    }
  }
}

void write_files_atomically(const std::vector<OutputFile>& files) {
  std::vector<fs::path> temps;
  try {
    for (const auto& f : files) {
      temps.push_back(is_stdout(f) || is_special_file(f.path) ? fs::path() : temporary_for(f));
      if (!temps.back().empty()) write_temporary(f, temps.back());
    }
  } catch (...) {
    for (const auto& t : temps) {
      if (!t.empty()) remove_quietly(t);
    }
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (is_stdout(files[i])) continue;  // once every file is in place
    if (temps[i].empty()) {
      write_in_place(files[i]);
      continue;
    }
    std::error_code ec;
    fs::rename(temps[i], files[i].path, ec);
    if (ec) {
      for (std::size_t j = i; j < files.size(); ++j) {
        if (!temps[j].empty()) remove_quietly(temps[j]);
      }
      throw InputError(files[i].option, "cannot write '" + files[i].path + "': " + ec.message());
    }
  }
  for (const auto& f : files) {
    if (is_stdout(f)) std::cout << f.text;
  }
}

void write_file_atomically(const std::string& file, const std::string& text,
                           const std::string& option) {
  write_files_atomically({{option, file, text}});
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
