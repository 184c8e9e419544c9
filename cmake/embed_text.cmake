# cmake -DINPUT=file -DOUTPUT=file.cpp -DFUNCTION=name -P embed_text.cmake
#
# Writes a C++ source defining `const std::string& sprout::NAME()`, whose text is INPUT's bytes:
# how the 3-D page's scripts (three.js, scene.js) are built into the library, so that the
# program needs no file of its own at run time. The text is cut into raw-string literals of at
# most 12000 bytes, under every compiler's limit on one literal (MSVC's is 16380), and appended
# piece by piece at first use, so no literal concatenation limit applies either.
cmake_minimum_required(VERSION 3.20)
foreach(var INPUT OUTPUT FUNCTION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "embed_text.cmake: ${var} is not set")
  endif()
endforeach()
file(READ "${INPUT}" text)
set(delimiter "sprout_embed")
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "embed_text.cmake: ${INPUT} contains the raw-string end )${delimiter}\"")
endif()
string(LENGTH "${text}" size)
set(piece 12000)
set(body "")
set(at 0)
while(at LESS size)
  string(SUBSTRING "${text}" ${at} ${piece} chunk)
  string(APPEND body "    t += R\"${delimiter}(${chunk})${delimiter}\";\n")
  math(EXPR at "${at} + ${piece}")
endwhile()
file(WRITE "${OUTPUT}"
"// Generated from ${INPUT} by cmake/embed_text.cmake at build time; not a source file.
#include \"sprout/figures/scene_assets.hpp\"

namespace sprout {

const std::string& ${FUNCTION}() {
  static const std::string text = [] {
    std::string t;
    t.reserve(${size});
${body}    return t;
  }();
  return text;
}

}  // namespace sprout
")
