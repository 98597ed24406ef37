# Writes OUT (a header defining TPD_GIT_COMMIT) with the source tree's commit, "-dirty" when it has
# uncommitted changes, "unknown" outside a git checkout; the file is rewritten only when that changes,
# so an unchanged commit rebuilds nothing. Run at every build: cmake -DSRC=... -DOUT=... -P git_commit.cmake
execute_process(COMMAND git -C "${SRC}" rev-parse --short=12 HEAD OUTPUT_VARIABLE commit
                OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SRC}" status --porcelain --untracked-files=no OUTPUT_VARIABLE changes
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    set(commit "${commit}-dirty")
  endif()
endif()
set(text "// Written by cmake/git_commit.cmake at build time.\n#pragma once\n#define TPD_GIT_COMMIT \"${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
