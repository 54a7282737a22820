# Writes OUT, the definition of ice::code_commit() (ice/version.hpp): the git
# commit of SOURCE_DIR, with "+changes" when the code (libice, librender,
# apps, CMake files) differs from it; "unknown" outside a git checkout. Run
# at every build; the file is rewritten only when its text changes, so an
# unchanged commit rebuilds nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse HEAD OUTPUT_VARIABLE sha
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR sha STREQUAL "")
  set(sha "unknown")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain -- libice librender apps CMakeLists.txt
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    set(sha "${sha}+changes")
  endif()
endif()
set(text "// Generated at build time by libice/commit.cmake.\n#include \"ice/version.hpp\"\n\nnamespace ice {\nconst char* code_commit() { return \"${sha}\"; }\n}  // namespace ice\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
