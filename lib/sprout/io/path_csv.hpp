#pragma once
// A path as CSV, the way spreadsheets and other tools write it: a header that names the columns
// x, y and z in any order and case (others, such as t, are ignored with a note), or no header
// and exactly x,y,z; commas, tabs or semicolons; a UTF-8 byte-order mark; "quoted" cells; blank
// lines and # comments.
#include <string>
#include <vector>

#include "sprout/base/types.hpp"

namespace sprout {

// Parses CSV text (`name` is the file's name for messages). Throws InputError("path", ...)
// naming the line, and the column where one is at fault: a header without x, y or z, or with
// one of them twice, a row of the wrong width, a cell that is not a finite number, more than
// 1,000,000 points. `notes` (may be null) receives what was read but not used.
Waypoints parse_path_csv(const std::string& text, const std::string& name,
                         std::vector<std::string>* notes);

}  // namespace sprout
