# Script mode (cmake -P), run at every build (bench/CMakeLists.txt): writes OUT, the commit the
# build is made from (HEAD of SOURCE), whether tracked files differ from it, and its committer
# time. At build time, not configure time: a build directory configured once and rebuilt at
# every commit (scripts/build, a CI cache) must say the commit it was built at, or a history of
# frame times files each run under a stale commit. OUT is rewritten only when its text changes,
# so a build at the same commit recompiles nothing.
set(commit "unknown")
set(dirty "false")
set(time "")
execute_process(COMMAND git -C "${SOURCE}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE head RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(rc EQUAL 0 AND head MATCHES "^[0-9a-f]+$")
  set(commit "${head}")
  execute_process(COMMAND git -C "${SOURCE}" log -1 --format=%cI HEAD
                  OUTPUT_VARIABLE time OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  # --no-optional-locks: a build must not take the index lock from a git command the user runs.
  execute_process(COMMAND git --no-optional-locks -C "${SOURCE}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0 OR NOT changes STREQUAL "")
    set(dirty "true")
  endif()
endif()
set(text "// Generated at build time by cmake/build_commit_script.cmake; do not edit.
#include \"report/build_commit.hpp\"

namespace texbench {
BuildCommit buildCommit() { return {\"${commit}\", ${dirty}, \"${time}\"}; }
}  // namespace texbench
")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}.tmp" "${text}")
  file(RENAME "${OUT}.tmp" "${OUT}")
endif()
