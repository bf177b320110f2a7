# Writes version.h with the git revision of the source tree at build time (not only at configure
# time), so a rebuilt binary never carries an older revision; the file is rewritten only when
# its content changes. Called by the cat_version target: cmake -DSRC=.. -DOUT=.. -P version.cmake
execute_process(COMMAND git describe --always --dirty --tags WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE CATEGORIZE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT CATEGORIZE_GIT_REVISION)
  set(CATEGORIZE_GIT_REVISION "unknown")
endif()
configure_file(${SRC}/src/version.h.in ${OUT} @ONLY)
