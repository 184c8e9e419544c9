#include "sprout/io/path_csv.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

constexpr std::size_t kMaxCsvPoints = 1000000;
constexpr const char* kUtf8Bom = "\xEF\xBB\xBF";

std::string csv_trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// A cell without the double quotes a spreadsheet may put around it.
std::string csv_unquote(std::string cell) {
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
    cell = csv_trim(cell.substr(1, cell.size() - 2));
  }
  return cell;
}

// A whole cell as one finite number. strtod, not stod: stod throws on a subnormal like 1e-320,
// which is finite; an overflow comes back as infinity and is refused.
bool csv_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// Splits on the separator keeping empty cells, the last one too ("1,2,3," has four cells).
std::vector<std::string> csv_cells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t at = line.find(separator, begin);
    cells.push_back(csv_unquote(csv_trim(line.substr(begin, at - begin))));
    if (at == std::string::npos) return cells;
    begin = at + 1;
  }
}

// Tab, then semicolon, then comma: the first the line holds (a comma CSV has neither of the
// others; a semicolon CSV may have decimal commas, which are then refused as numbers).
char csv_separator(const std::string& line) {
  if (line.find('\t') != std::string::npos) return '\t';
  if (line.find(';') != std::string::npos) return ';';
  return ',';
}

const char* separator_name(char separator) {
  return separator == '\t' ? "tab" : separator == ';' ? "semicolon" : "comma";
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A header is a first row in which no cell is a number.
bool is_header(const std::vector<std::string>& cells) {
  double ignored = 0;
  return std::none_of(cells.begin(), cells.end(),
                      [&](const std::string& c) { return csv_number(c, ignored); });
}

// Where x, y and z are, and the names of every column, from a header or for headerless x,y,z.
struct CsvColumns {
  std::array<std::size_t, 3> xyz{0, 1, 2};
  std::vector<std::string> names{"x", "y", "z"};
  bool from_header = false;
};

CsvColumns columns_of_header(const std::vector<std::string>& cells, const std::string& where,
                             const std::string& name, std::vector<std::string>* notes) {
  CsvColumns c;
  c.names = cells;
  c.from_header = true;
  std::array<std::optional<std::size_t>, 3> found;
  std::vector<std::string> ignored;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string n = lower(cells[i]);
    const int axis = n == "x" ? 0 : n == "y" ? 1 : n == "z" ? 2 : -1;
    if (axis < 0) {
      ignored.push_back("'" + cells[i] + "' (column " + std::to_string(i + 1) + ")");
      continue;
    }
    auto& slot = found[static_cast<std::size_t>(axis)];
    if (slot) {
      throw InputError("path", where + ": the header names '" + n + "' twice (columns " +
                                   std::to_string(*slot + 1) + " and " + std::to_string(i + 1) +
                                   ")");
    }
    slot = i;
  }
  std::string listed;
  for (const auto& cell : cells) listed += (listed.empty() ? "" : ", ") + cell;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (!found[axis]) {
      throw InputError("path", where + ": the header has no '" + std::string(1, "xyz"[axis]) +
                                   "' column (it names " + listed +
                                   "; a path needs columns x, y and z, in any order)");
    }
    c.xyz[axis] = *found[axis];
  }
  if (notes && !ignored.empty()) {
    std::string list;
    for (const auto& i : ignored) list += (list.empty() ? "" : ", ") + i;
    notes->push_back(name + ": ignored column" + (ignored.size() > 1 ? "s " : " ") + list +
                     ": a path is read from x, y and z");
  }
  return c;
}

std::string columns_text(const CsvColumns& c) {
  std::string text;
  for (const auto& n : c.names) text += (text.empty() ? "" : ",") + n;
  return text;
}

}  // namespace

Waypoints parse_path_csv(const std::string& text, const std::string& name,
                         std::vector<std::string>* notes) {
  std::istringstream in(text.rfind(kUtf8Bom, 0) == 0 ? text.substr(3) : text);
  Waypoints path;
  std::optional<CsvColumns> columns;  // set by the first row
  char separator = ',';
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    line = csv_trim(line);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = name + " line " + std::to_string(line_no);
    if (!columns) separator = csv_separator(line);
    const std::vector<std::string> cells = csv_cells(line, separator);
    if (!columns) {
      columns = is_header(cells) ? columns_of_header(cells, where, name, notes) : CsvColumns{};
      if (columns->from_header) continue;
    }
    if (cells.size() != columns->names.size()) {
      throw InputError("path", where + ": expected " + std::to_string(columns->names.size()) +
                                   " columns (" + columns_text(*columns) + ", " +
                                   separator_name(separator) + "-separated), got " +
                                   std::to_string(cells.size()));
    }
    Vec3 p;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const std::size_t col = columns->xyz[axis];
      if (!csv_number(cells[col], p[static_cast<int>(axis)])) {
        throw InputError("path", where + ", column " + std::to_string(col + 1) + " (" +
                                     columns->names[col] + "): '" + cells[col] +
                                     "' is not a finite number");
      }
    }
    if (path.size() == kMaxCsvPoints) {
      throw InputError("path", name + ": more than 1000000 points (the limit of path points)");
    }
    path.push_back(p);
  }
  return path;
}

}  // namespace sprout
