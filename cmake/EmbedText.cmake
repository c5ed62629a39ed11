# Writes OUTPUT, a C++ source defining `std::string_view phongd::NAME()` that
# returns the text of INPUT. Run at build time, so editing INPUT rebuilds what
# embeds it.
file(READ "${INPUT}" _text)
string(FIND "${_text}" ")phongd\"" _clash)
if(NOT _clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw string's delimiter )phongd\"")
endif()
set(_body "// Generated from ${INPUT} by cmake/EmbedText.cmake. Do not edit.\n#include <string_view>\n\nnamespace phongd {\n\nstd::string_view ${NAME}() {\n    static const char text[] = R\"phongd(${_text})phongd\";\n    return {text, sizeof text - 1};\n}\n\n}  // namespace phongd\n")
file(WRITE "${OUTPUT}.tmp" "${_body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
