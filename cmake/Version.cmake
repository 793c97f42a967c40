# version.hpp with the project version and the git revision, refreshed at every build (run.json records
# the revision; taken only at configure time it went stale with every commit after it)
set(_version_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PROJECT_BINARY_DIR}/generated/wearplace_version.hpp
                  -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/VersionStamp.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_version_args})  # the header exists before the first build
add_custom_target(wearplace_version COMMAND ${CMAKE_COMMAND} ${_version_args}
                  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/wearplace_version.hpp VERBATIM)
