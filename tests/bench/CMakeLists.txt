# Google Benchmark programs (off by default: -DWEARPLACE_BUILD_BENCHMARKS=ON). Results and the machine
# they ran on go to docs/PERFORMANCE.md.
if(NOT TARGET wearplace_oracles)
  add_library(wearplace_oracles STATIC ../oracles/kdl_oracle.cpp)
  target_include_directories(wearplace_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(wearplace_oracles PUBLIC Eigen3::Eigen PRIVATE wearplace_kdl wearplace_urdfdom wearplace_options)
endif()

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE wearplace_dynamics wearplace_kinematics wearplace_oracles
  SimTKsimbody benchmark::benchmark wearplace_options)
# the raw-Simbody baseline includes Simbody through src/dynamics/simbody_model.hpp
set_source_files_properties(bench_dynamics.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
target_include_directories(bench_dynamics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(bench_dynamics PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_path bench_path.cpp)
target_link_libraries(bench_path PRIVATE wearplace_path benchmark::benchmark wearplace_options)
target_include_directories(bench_path PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(bench_path PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE wearplace_kinematics wearplace_path wearplace_oracles benchmark::benchmark wearplace_options)
target_include_directories(bench_kinematics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(bench_kinematics PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_cell bench_cell.cpp)
target_link_libraries(bench_cell PRIVATE wearplace_cell benchmark::benchmark wearplace_options)
target_include_directories(bench_cell PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_executable(bench_search bench_search.cpp)
target_link_libraries(bench_search PRIVATE wearplace_search wearplace_oracles benchmark::benchmark wearplace_options)
target_include_directories(bench_search PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(bench_search PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# not a Google Benchmark: a table of ff against the dynamics sampling, for docs/PERFORMANCE.md
add_executable(dynamics_convergence dynamics_convergence.cpp)
target_link_libraries(dynamics_convergence PRIVATE wearplace_search wearplace_study wearplace_options)
target_include_directories(dynamics_convergence PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(dynamics_convergence PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# not a Google Benchmark: the refinement past the grid against a finer grid over the same basins
add_executable(refine_value refine_value.cpp)
target_link_libraries(refine_value PRIVATE wearplace_search wearplace_study wearplace_options)
target_include_directories(refine_value PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(refine_value PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# a large STEP assembly loaded as a cell object: the test writes it with OpenCASCADE (the product reads
# it through src/cell alone)
add_executable(cad_load cad_load.cpp)
target_link_libraries(cad_load PRIVATE wearplace_cell TKXDESTEP TKSTEP TKTopAlgo TKBRep wearplace_options)
target_include_directories(cad_load PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(cad_load SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_compile_definitions(cad_load PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# not a Google Benchmark: the per-chunk cost and bytes measured, and a model of the search on many MPI
# ranks (docs/scale-out.md)
add_executable(scale_model scale_model.cpp)
target_link_libraries(scale_model PRIVATE wearplace_search wearplace_study wearplace_options)
target_include_directories(scale_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(scale_model PRIVATE WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
