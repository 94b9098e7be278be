# Writes OUT, a C++ file that holds each of FILES (paths relative to ROOT) as a
# string, looked up by that path through tethersim::EmbeddedFile(); FUNCTION
# names the function that returns them (default EmbeddedFiles).
if(NOT FUNCTION)
  set(FUNCTION EmbeddedFiles)
endif()
set(body "#include <map>\n#include <string>\n#include <string_view>\nnamespace tethersim {\nconst std::map<std::string, std::string_view>& ${FUNCTION}() {\n  static const std::map<std::string, std::string_view> files = {\n")
string(REPLACE "," ";" FILES "${FILES}")
foreach(f ${FILES})
  file(READ ${ROOT}/${f} content HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" escaped "${content}")
  string(APPEND body "    {\"${f}\", std::string_view(\"${escaped}\", sizeof(\"${escaped}\") - 1)},\n")
endforeach()
string(APPEND body "  };\n  return files;\n}\n}  // namespace tethersim\n")
file(WRITE ${OUT}.tmp "${body}")
file(RENAME ${OUT}.tmp ${OUT})
