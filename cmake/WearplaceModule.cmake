# wearplace_module(NAME SOURCES ... [PUBLIC dep...] [PRIVATE dep...])
# One static library per stage of the data flow (DESIGN.md, Layout). Third-party libraries
# are linked PRIVATE so their headers stay inside the module that owns them.
function(wearplace_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(wearplace_${name} STATIC ${ARG_SOURCES})
  target_include_directories(wearplace_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(wearplace_${name} PUBLIC ${ARG_PUBLIC} PRIVATE wearplace_options ${ARG_PRIVATE})
  # sanitizer flags must reach the final link too
  if(WEARPLACE_SANITIZE)
    target_link_options(wearplace_${name} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

# embed_text_file(OUT VAR FILE): a .cpp defining `extern const char VAR[]` with the file's bytes
function(embed_text_file out var file)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DVAR=${var} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
    DEPENDS ${file} ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
    COMMENT "Embedding ${file}")
endfunction()
