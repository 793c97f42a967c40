# libFuzzer targets (tests/fuzz/README.md): a clang build with WEARPLACE_FUZZ=ON instruments the
# project's own code for coverage with ASan and UBSan; each target links libFuzzer's main.
function(wearplace_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} wearplace_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name})
endfunction()

add_custom_target(fuzz_targets)
wearplace_fuzz_target(fuzz_path wearplace_path)
wearplace_fuzz_target(fuzz_study wearplace_study)
wearplace_fuzz_target(fuzz_cell wearplace_cell)
wearplace_fuzz_target(fuzz_urdf wearplace_robot)
wearplace_fuzz_target(fuzz_csv wearplace_io wearplace_path wearplace_measure)
wearplace_fuzz_target(fuzz_mesh wearplace_cell)
wearplace_fuzz_target(fuzz_part wearplace_distributed)
