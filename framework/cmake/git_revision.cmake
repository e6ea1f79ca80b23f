# Writes OUT, the definition of bedload::gitRevision(), with `git describe
# --always --dirty` of SOURCE_DIR ("unknown" outside a git clone); run at every
# build, it touches OUT only when the revision changed, so that an unchanged
# tree rebuilds nothing and every binary reports the revision it was built from.
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT revision)
  set(revision unknown)
endif()
set(text "// Generated at build time by framework/cmake/git_revision.cmake.\n#include \"bedload/version.hpp\"\n\nconst char* bedload::gitRevision() { return \"${revision}\"; }\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
