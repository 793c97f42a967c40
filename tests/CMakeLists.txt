# Tests mirror src/: one test program per module, labelled `unit` (library, run under the sanitizers
# too) or `integration` (runs the real binary). Benchmarks live in tests/bench.

if(WEARPLACE_BUILD_TESTS)
  include(GoogleTest)

  # the dynamics oracles, test-only: KDL (built from urdfdom directly) and MuJoCo (its own URDF importer)
  add_library(wearplace_oracles STATIC oracles/kdl_oracle.cpp oracles/mujoco_oracle.cpp)
  target_include_directories(wearplace_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(wearplace_oracles PUBLIC Eigen3::Eigen PRIVATE wearplace_kdl wearplace_urdfdom mujoco::mujoco wearplace_options)

  # every test program labelled `unit`, for the sanitizer build (`cmake --build ... --target unit_tests`)
  add_custom_target(unit_tests)

  function(wearplace_test name)
    cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
    if(ARG_LABEL STREQUAL "unit")
      add_dependencies(unit_tests ${name})
    endif()
    add_executable(${name} ${ARG_SOURCES})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main wearplace_options)
    target_compile_definitions(${name} PRIVATE
      WEARPLACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      WEARPLACE_BINARY="$<TARGET_FILE:wearplace>")
    if(WEARPLACE_SANITIZE)
      # Mesa's own leaks (tests/lsan.supp); ours are still reported
      gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60
        ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
    else()
      gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
    endif()
  endfunction()

  wearplace_test(test_core LABEL unit SOURCES core/test_text.cpp core/test_error.cpp core/test_spatial.cpp
    LIBS wearplace_core)
  wearplace_test(test_io LABEL unit SOURCES io/test_yaml.cpp io/test_csv.cpp io/test_json_reader.cpp io/test_base64.cpp LIBS wearplace_io)
  wearplace_test(test_robot LABEL unit SOURCES robot/test_urdf_loader.cpp robot/test_xacro.cpp LIBS wearplace_robot wearplace_kinematics)
  wearplace_test(test_path LABEL unit SOURCES path/test_profile.cpp path/test_timed_path.cpp path/test_path_file.cpp
    path/test_pose_csv.cpp path/test_urscript.cpp LIBS wearplace_path)
  wearplace_test(test_kinematics LABEL unit SOURCES kinematics/test_forward_kinematics.cpp
    kinematics/test_inverse_kinematics.cpp kinematics/test_joint_rates.cpp kinematics/test_path_kinematics.cpp
    kinematics/test_arm_lanes.cpp kinematics/test_wrist_ik.cpp
    LIBS wearplace_kinematics wearplace_oracles wearplace_path)
  wearplace_test(test_cell LABEL unit SOURCES cell/test_mesh.cpp cell/test_file_checks.cpp cell/test_distance.cpp cell/test_clearance.cpp cell/test_cell_file.cpp cell/test_cad.cpp
    cell/test_mesh_tree.cpp LIBS wearplace_cell wearplace_kinematics)
  # the 13 real arms' bodies against a brute-force oracle and their data checks: integration (tens of
  # seconds; too slow under the sanitizers)
  wearplace_test(test_robot_shapes LABEL integration SOURCES cell/test_robot_shapes.cpp problem/test_robot_checks.cpp
    LIBS wearplace_problem)
  wearplace_test(test_problem LABEL unit SOURCES problem/test_problem.cpp problem/test_redundancy.cpp LIBS wearplace_problem)
  wearplace_test(test_wear LABEL unit SOURCES search/test_wear.cpp LIBS wearplace_search)
  # whole searches of small studies: labelled integration (seconds each; too slow under the sanitizers)
  wearplace_test(test_search LABEL integration SOURCES search/test_search.cpp search/test_recorded_path.cpp
    LIBS wearplace_search wearplace_oracles)
  wearplace_test(test_refine LABEL integration SOURCES search/test_refine.cpp LIBS wearplace_search)
  wearplace_test(test_measure LABEL unit SOURCES measure/test_compare.cpp LIBS wearplace_measure)
  wearplace_test(test_report LABEL unit SOURCES report/test_report.cpp LIBS wearplace_report wearplace_io)
  wearplace_test(test_dynamics LABEL unit SOURCES dynamics/test_inverse_dynamics.cpp support/allocation_counter.cpp
    LIBS wearplace_dynamics wearplace_kinematics wearplace_oracles)
  wearplace_test(test_app LABEL integration SOURCES app/test_torques_command.cpp app/test_path_command.cpp app/test_cell_command.cpp app/test_run_command.cpp
    app/test_report_command.cpp app/test_command_ux.cpp app/test_real_robots.cpp app/test_hostile_inputs.cpp app/test_cad_cell.cpp app/test_robot_command.cpp
    LIBS wearplace_io wearplace_robot wearplace_dynamics wearplace_path wearplace_report)
  add_dependencies(test_app wearplace)
  wearplace_test(test_compare_command LABEL integration SOURCES app/test_compare_command.cpp LIBS wearplace_measure wearplace_io)
  add_dependencies(test_compare_command wearplace)
  wearplace_test(test_scale_out LABEL integration SOURCES app/test_scale_out.cpp LIBS wearplace_io)
  add_dependencies(test_scale_out wearplace)
  if(MPI_CXX_FOUND)
    target_compile_definitions(test_scale_out PRIVATE WEARPLACE_HAVE_MPI)
  endif()

  # the scale-out examples (Slurm, Kubernetes, Slurm with MPI) run as their schedulers would run them
  add_test(NAME scale_out_examples
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/scale_out_examples.sh $<TARGET_FILE:wearplace> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scale_out_examples PROPERTIES LABELS integration TIMEOUT 300)

  # the README's quick start, its commands taken literally from the README
  add_test(NAME readme_quick_start
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/readme_quick_start.sh $<TARGET_FILE:wearplace> ${PROJECT_SOURCE_DIR})
  set_tests_properties(readme_quick_start PROPERTIES LABELS integration TIMEOUT 300)

  # the report in a real headless Chromium (chromium-driver, python3-selenium): exit 77 = skipped
  add_test(NAME report_in_chromium
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:wearplace> ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/test-artefacts/report)
  set_tests_properties(report_in_chromium PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

if(WEARPLACE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
