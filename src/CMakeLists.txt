# One static library per stage (docs/architecture.md); the command is a thin main on top.
wearplace_module(core
  SOURCES core/error.cpp core/diagnostics.cpp core/text.cpp core/spatial.cpp core/simd.cpp core/host.cpp core/fault.cpp
  PUBLIC Eigen3::Eigen fmt::fmt)

wearplace_module(io
  SOURCES io/yaml.cpp io/csv.cpp io/pose_keys.cpp io/json_writer.cpp io/json_reader.cpp io/stl.cpp io/read_file.cpp io/output_folder.cpp io/atomic_file.cpp io/base64.cpp io/output_series.cpp
  PUBLIC wearplace_core
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

set(_ur3 ${PROJECT_SOURCE_DIR}/assets/robots/ur3/ur3.urdf)
embed_text_file(${PROJECT_BINARY_DIR}/generated/builtin_ur3.cpp builtin_ur3_urdf ${_ur3})
wearplace_module(robot
  SOURCES robot/robot_model.cpp robot/urdf_loader.cpp robot/srdf.cpp robot/xacro_expression.cpp robot/xacro.cpp robot/builtin_robots.cpp
          ${PROJECT_BINARY_DIR}/generated/builtin_ur3.cpp
  PUBLIC wearplace_core
  PRIVATE wearplace_io wearplace_urdfdom wearplace_tinyxml)

wearplace_module(kinematics
  SOURCES kinematics/forward_kinematics.cpp kinematics/inverse_kinematics.cpp kinematics/joint_rates.cpp kinematics/path_kinematics.cpp kinematics/branch_tracker.cpp kinematics/wrist_ik.cpp
          kinematics/arm_lanes.cpp kinematics/arm_lanes_avx2.cpp
  PUBLIC wearplace_robot)
# the tracker's SIMD lanes (kinematics/arm_lanes.hpp): the AVX2 kernel in a file of its own, chosen at
# run time; both kernels without fused multiply-adds, so that every CPU gets the same numbers
set_source_files_properties(kinematics/arm_lanes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(kinematics/arm_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")

# path_file.hpp takes an io::YamlNode (our own type, not yaml-cpp's) for studies that inline a path
wearplace_module(path
  SOURCES path/geometry.cpp path/profile.cpp path/timed_path.cpp path/path_file.cpp path/pose_csv.cpp path/urscript.cpp
  PUBLIC wearplace_core wearplace_io)

# assimp (mesh.cpp), OpenCASCADE (cad_import.cpp) and Embree (clearance.cpp) stay inside this module
wearplace_module(cell
  SOURCES cell/distance.cpp cell/mesh.cpp cell/file_checks.cpp cell/cad_import.cpp cell/cell.cpp cell/capsule_fit.cpp cell/mesh_tree.cpp cell/pair_cells.cpp cell/collision_shapes.cpp cell/clearance.cpp cell/displacement_due_avx2.cpp
  PUBLIC wearplace_core wearplace_io wearplace_robot wearplace_kinematics
  PRIVATE assimp::assimp embree fcl TKXDESTEP TKXDEIGES TKXCAF TKLCAF TKMesh TKBRep TKTopAlgo TKernel TKMath)
# OpenCASCADE's headers are third-party: no warnings of ours for them
target_include_directories(wearplace_cell SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
# the clearance's due test (cell/displacement_due.hpp) in 4 AVX2 lanes where the CPU has them, chosen
# at run time; without fused multiply-adds, so that every CPU skips the same tests
set_source_files_properties(cell/clearance.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(cell/displacement_due_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma;-ffp-contract=off")

wearplace_module(dynamics
  SOURCES dynamics/inverse_dynamics.cpp dynamics/newton_euler.cpp
  PUBLIC wearplace_robot
  PRIVATE SimTKsimbody)
# Debian's Simbody is built without NDEBUG and its State layout depends on it (docs/dependencies.md):
# every translation unit that includes Simbody headers is compiled with NDEBUG undefined.
set_source_files_properties(dynamics/inverse_dynamics.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")

# the study file: robot, tool, cell, trajectories, search and simulation settings as plain structs
wearplace_module(study
  SOURCES study/study_file.cpp
  PUBLIC wearplace_core wearplace_io wearplace_robot wearplace_path wearplace_cell)

# the prepared problem: robot, tool, sampled trajectories and their dynamics layouts, cell, limits, grid
wearplace_module(problem
  SOURCES problem/grid.cpp problem/dynamics_layout.cpp problem/trajectories.cpp problem/arms.cpp problem/problem.cpp problem/robot_checks.cpp
  PUBLIC wearplace_core wearplace_study wearplace_kinematics wearplace_cell wearplace_dynamics wearplace_path)

# the placement search: candidate evaluation, wear criterion, ranking, refinement past the grid (NLopt,
# in refine.cpp only)
wearplace_module(search
  SOURCES search/wear.cpp search/evaluate.cpp search/candidate_results.cpp search/search.cpp search/refine.cpp search/results_writer.cpp
  PUBLIC wearplace_problem
  PRIVATE TBB::tbb NLopt::nlopt)

# scale-out: shards of a search and their merge (parts.cpp); Open MPI's ranks (mpi_exchange.cpp, the only
# file that includes mpi.h, built when the build finds MPI)
if(MPI_CXX_FOUND)
  set(_cluster distributed/mpi_cluster.cpp)
  set(_mpi MPI::MPI_CXX)
else()
  set(_cluster distributed/no_mpi_cluster.cpp)
  set(_mpi)
endif()
wearplace_module(distributed
  SOURCES distributed/parts.cpp distributed/cluster_common.cpp ${_cluster}
  PUBLIC wearplace_search
  PRIVATE wearplace_io ${_mpi})

# recordings of the real robot (UR RTDE logs) and their comparison with the simulation of a run's locations
wearplace_module(measure
  SOURCES measure/rtde_log.cpp measure/comparison.cpp measure/comparison_file.cpp measure/folder_comparison.cpp
  PUBLIC wearplace_search
  PRIVATE wearplace_io)

# the report: charts (SVG), renders (OSMesa, libpng) and the HTML (kainjow mustache); templates embedded
embed_text_file(${PROJECT_BINARY_DIR}/generated/report_template.cpp report_template ${PROJECT_SOURCE_DIR}/templates/report.html.mustache)
embed_text_file(${PROJECT_BINARY_DIR}/generated/report_css.cpp report_css ${PROJECT_SOURCE_DIR}/templates/report.css)
wearplace_module(report
  SOURCES report/svg.cpp report/charts.cpp report/render.cpp report/folder.cpp report/views.cpp report/sections.cpp report/report.cpp report/changes.cpp
          ${PROJECT_BINARY_DIR}/generated/report_template.cpp ${PROJECT_BINARY_DIR}/generated/report_css.cpp
  PUBLIC wearplace_core
  PRIVATE wearplace_io PkgConfig::OSMESA PNG::PNG)

# printing a page to PDF through headless Chromium (a child process; no library)
wearplace_module(pdf
  SOURCES pdf/print_pdf.cpp
  PUBLIC wearplace_core)

# the default study of `wearplace` with no arguments: the paper's study and its paths, embedded
set(_default_sources ${PROJECT_BINARY_DIR}/generated/default_study.cpp)
embed_text_file(${PROJECT_BINARY_DIR}/generated/default_study.cpp default_study ${PROJECT_SOURCE_DIR}/examples/ur3-paper/study.yaml)
foreach(_p A B C D E)
  string(TOLOWER ${_p} _l)
  embed_text_file(${PROJECT_BINARY_DIR}/generated/default_path_${_l}.cpp default_path_${_l} ${PROJECT_SOURCE_DIR}/examples/paths/${_p}.yaml)
  list(APPEND _default_sources ${PROJECT_BINARY_DIR}/generated/default_path_${_l}.cpp)
endforeach()
foreach(_f study path cell)
  embed_text_file(${PROJECT_BINARY_DIR}/generated/init_${_f}.cpp init_${_f} ${PROJECT_SOURCE_DIR}/templates/init/${_f}.yaml)
  list(APPEND _default_sources ${PROJECT_BINARY_DIR}/generated/init_${_f}.cpp)
endforeach()
wearplace_module(app
  SOURCES app/cli.cpp app/default_study.cpp app/init_command.cpp ${_default_sources} app/torques_command.cpp app/robot_command.cpp app/path_command.cpp app/cell_command.cpp app/run_command.cpp app/inspect_command.cpp app/report_command.cpp app/progress.cpp app/validate_command.cpp app/compare_command.cpp app/merge_command.cpp
  PUBLIC wearplace_core
  PRIVATE wearplace_io wearplace_path wearplace_robot wearplace_kinematics wearplace_cell wearplace_dynamics wearplace_study wearplace_problem wearplace_search wearplace_measure wearplace_distributed wearplace_report wearplace_pdf CLI11::CLI11 spdlog::spdlog)

add_dependencies(wearplace_app wearplace_version)  # cli.cpp and run_command.cpp include the version header

add_executable(wearplace app/main.cpp)
target_link_libraries(wearplace PRIVATE wearplace_app wearplace_options)
set_target_properties(wearplace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
