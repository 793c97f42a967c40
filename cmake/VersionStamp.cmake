# Script (cmake -P): writes OUTPUT, the version header, from SOURCE_DIR's git revision and
# PROJECT_VERSION. configure_file rewrites the file only when its text changes, so a build recompiles
# what includes it only after a new commit or a change between a clean and a modified tree.
set(WEARPLACE_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0 AND _rev)
    set(WEARPLACE_GIT_REVISION ${_rev})
  endif()
endif()
configure_file(${SOURCE_DIR}/cmake/version.hpp.in ${OUTPUT} @ONLY)
