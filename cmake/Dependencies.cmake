# Every third-party lookup of the project, in one place.
# Debian 12 packages: scripts/install-deps.sh installs them.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Simbody 3.7 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
# STEP and IGES (src/cell/cad_import.cpp): OpenCASCADE's data exchange with names and colours (XCAF)
find_package(OpenCASCADE CONFIG REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization ApplicationFramework DataExchange)
# its visualization toolkits ask their users to link libGL, which their own libraries do not need: beside
# libOSMesa it would take over the renders' GL calls (DESIGN.md, traps), so it is dropped here
foreach(_occt_target TKV3d TKOpenGl)
  if(TARGET ${_occt_target})
    get_target_property(_occt_libs ${_occt_target} INTERFACE_LINK_LIBRARIES)
    list(REMOVE_ITEM _occt_libs GL)
    set_target_properties(${_occt_target} PROPERTIES INTERFACE_LINK_LIBRARIES "${_occt_libs}")
  endif()
endforeach()
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
# NLopt (libnlopt-dev): the refinement past the grid (search/refine.cpp), through its C interface
find_package(NLopt 2.7 CONFIG REQUIRED)
# OSMesa through pkg-config only: never libGL/libOpenGL beside it (DESIGN.md, traps: every GL call
# would become a no-op)
# Open MPI (optional): `mpirun -np N wearplace run` shares a search among N processes (src/distributed)
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the C++ bindings are deprecated)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  message(STATUS "MPI ${MPI_CXX_VERSION} found: mpirun runs a search over several processes")
else()
  message(STATUS "MPI not found: a run is one process (--shard and merge still split it); install libopenmpi-dev for mpirun")
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# urdfdom's config defines urdfdom::urdfdom_model but its include dirs come as a variable
if(NOT TARGET urdfdom::urdfdom_model)
  message(FATAL_ERROR "urdfdom found but target urdfdom::urdfdom_model is missing")
endif()
add_library(wearplace_urdfdom INTERFACE)
target_link_libraries(wearplace_urdfdom INTERFACE urdfdom::urdfdom_model ${console_bridge_LIBRARIES})
target_include_directories(wearplace_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})

# TinyXML (urdfdom's own XML parser, libtinyxml-dev): the SRDF reader's; no CMake config of its own
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
add_library(wearplace_tinyxml INTERFACE)
target_link_libraries(wearplace_tinyxml INTERFACE ${TINYXML_LIBRARY})
target_include_directories(wearplace_tinyxml SYSTEM INTERFACE ${TINYXML_INCLUDE_DIR})

# FCL 0.7 (libfcl-dev): mesh-to-mesh distances of the robot's links, in the cell module only
find_package(fcl REQUIRED)

if(WEARPLACE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # KDL: test oracle only; no imported target (DESIGN.md, traps)
  find_package(orocos_kdl REQUIRED)
  add_library(wearplace_kdl INTERFACE)
  target_link_libraries(wearplace_kdl INTERFACE ${orocos_kdl_LIBRARIES})
  target_include_directories(wearplace_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
  # MuJoCo: the second dynamics oracle; Debian's target lists a missing include dir (libqhull_r): filtered out
  find_package(mujoco REQUIRED)
  get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  list(FILTER _mujoco_includes EXCLUDE REGEX "libqhull_r")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_includes}")
endif()
if(WEARPLACE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  if(NOT TARGET wearplace_kdl)
    find_package(orocos_kdl REQUIRED)
    add_library(wearplace_kdl INTERFACE)
    target_link_libraries(wearplace_kdl INTERFACE ${orocos_kdl_LIBRARIES})
    target_include_directories(wearplace_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
  endif()
endif()
