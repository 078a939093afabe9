cmake_minimum_required(VERSION 3.18)
project(shockbench LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# All dependencies come from Debian's packages (scripts/install-deps); README says why each is here.
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(OpenMP REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_compile_options(-Wall -Wextra)

# ---- workbench: units, cards, cases, geometry, references, analysis, output -------------------
# base/ input/ geometry/ physics/ reference/ analysis/ output/ run/: nothing here includes a method.
file(GLOB_RECURSE WORKBENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/workbench/*.cpp)
add_library(sb_workbench STATIC ${WORKBENCH_SOURCES})
target_include_directories(sb_workbench PUBLIC ${PROJECT_SOURCE_DIR} ${GMSH_INCLUDE_DIR})
target_link_libraries(sb_workbench PUBLIC fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                                           ${GMSH_LIBRARY}
                                           OpenMP::OpenMP_CXX)
target_compile_definitions(sb_workbench PUBLIC SB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# VTK writes the VTU/PVD field output (workbench/output/vtk_output.cpp; tests read it back with VTK).
target_link_libraries(sb_workbench PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::IOXML)

# ---- lattice: the DLSM (no deal.II here) ------------------------------------------------------
file(GLOB LATTICE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lattice/*.cpp)
if(LATTICE_SOURCES)
  add_library(sb_lattice STATIC ${LATTICE_SOURCES})
  target_link_libraries(sb_lattice PUBLIC sb_workbench Eigen3::Eigen)
  target_compile_options(sb_lattice PRIVATE -march=x86-64-v2)
endif()

# ---- continuum: explicit deal.II model --------------------------------------------------------
file(GLOB CONTINUUM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/continuum/*.cpp)
if(CONTINUUM_SOURCES)
  find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
  # deal_ii_setup_target() uses the plain target_link_libraries signature; an interface target
  # with the same include directories and library keeps every target on the keyword signature.
  if(NOT TARGET ${DEAL_II_TARGET_RELEASE})
    include(${DEAL_II_TARGET_CONFIG}) # deal.II defines its imported targets lazily
  endif()
  add_library(sb_dealii INTERFACE)
  target_compile_definitions(sb_dealii INTERFACE ${DEAL_II_USER_DEFINITIONS})
  target_include_directories(sb_dealii SYSTEM INTERFACE ${DEAL_II_INCLUDE_DIRS})
  target_link_libraries(sb_dealii INTERFACE ${DEAL_II_TARGET_RELEASE})
  add_library(sb_continuum STATIC ${CONTINUUM_SOURCES})
  target_link_libraries(sb_continuum PUBLIC sb_workbench sb_dealii)
endif()

# ---- coupling: the continuum-to-lattice handoff (bridging domain) ---------------------------
file(GLOB COUPLING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/coupling/*.cpp)
add_library(sb_coupling STATIC ${COUPLING_SOURCES})
target_include_directories(sb_coupling PUBLIC ${PROJECT_SOURCE_DIR})
# It sits on both methods (coupled_model.cpp), which every program linking it gets whole from
# sb_link_methods (a library linked both whole and plain is refused by CMake).
target_link_libraries(sb_coupling PUBLIC sb_workbench sb_dealii Eigen3::Eigen)

# Each method registers its laws with the input layer from a static object in its law_registry.cpp
# (workbench/input/law_catalog.hpp): the case schema's law names and the card's law keys come from
# the registries. Every program that reads a case links both methods whole, so that those objects
# are kept although nothing calls them.
function(sb_link_methods target)
  target_link_libraries(${target} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,sb_lattice>"
                                          "$<LINK_LIBRARY:WHOLE_ARCHIVE,sb_continuum>")
endfunction()

# ---- the app: the command-line program on top of the workbench and the methods ------------------
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
add_executable(shockbench ${CLI_SOURCES})
target_link_libraries(shockbench PRIVATE sb_workbench sb_coupling CLI11::CLI11)
sb_link_methods(shockbench)
set_target_properties(shockbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# ---- tests --------------------------------------------------------------------------------------
enable_testing()
include(GoogleTest)
function(sb_test_suite name dir)
  file(GLOB SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${dir}/*.cpp)
  if(SOURCES)
    add_executable(${name} ${SOURCES})
    target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
    sb_link_methods(${name})
    target_compile_definitions(${name} PRIVATE SB_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
  endif()
endfunction()
sb_test_suite(tests_workbench workbench sb_workbench)
sb_test_suite(tests_lattice lattice)
sb_test_suite(tests_coupling coupling sb_coupling)
if(TARGET sb_continuum)
  sb_test_suite(tests_continuum continuum)
  # 1 rank against 2 ranks through Open MPI's launcher (Debian's openmpi-bin, scripts/install-deps).
  find_program(SB_MPIEXEC NAMES mpiexec mpirun REQUIRED)
  add_test(NAME ContinuumMpi.TwoRanksWriteTheGaugesOfOne
           COMMAND ${PROJECT_SOURCE_DIR}/tests/continuum/mpi_ranks_agree.sh ${SB_MPIEXEC}
                   $<TARGET_FILE:shockbench> $<TARGET_FILE:continuum_mpi_ranks> ${PROJECT_SOURCE_DIR}/cases/zhao2021/lgg_385.toml
                   ${PROJECT_BINARY_DIR}/test-mpi-ranks)
  # CI runs as root; Open MPI refuses that unless told twice.
  set_tests_properties(ContinuumMpi.TwoRanksWriteTheGaugesOfOne PROPERTIES TIMEOUT 600
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
# The layers (workbench <- methods <- app), checked on the include lines.
add_test(NAME Layers.IncludeGraphHasNoArrowFromWorkbenchToAMethod
         COMMAND ${PROJECT_SOURCE_DIR}/tests/layers/include_graph.sh ${PROJECT_SOURCE_DIR})
# CLI tests run the real executable (error text, output contract).
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/*.cpp)
if(CLI_TESTS)
  sb_test_suite(tests_cli cli sb_workbench)
  add_dependencies(tests_cli shockbench)
endif()

# ---- benchmarks ---------------------------------------------------------------------------------
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(bname ${src} NAME_WE)
  add_executable(${bname} ${src})
  target_link_libraries(${bname} PRIVATE sb_workbench sb_coupling)
  sb_link_methods(${bname})
  set_target_properties(${bname} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()

# Every bench program runs once under CTest in a short mode (small sizes, few steps, one round):
# the figures are not checked here (the README's come from the full runs), but a bench that no
# longer builds, aborts or fails its own checks fails CI. continuum_mpi_ranks runs in
# ContinuumMpi.TwoRanksWriteTheGaugesOfOne above.
set(SB_BENCH_SHORT_ARGS
    "continuum_matrix_free@${PROJECT_BINARY_DIR}@4"
    "coupling_reflection@short"
    "lattice_calibration_cube@1"
    "lattice_bond_strain_spread@1@6"
    "coupled_vs_lattice@--case@${PROJECT_SOURCE_DIR}/cases/verification/confined_bar_coupled.toml@--realizations@1"
    "lattice_convergence@2@--realizations@2@--threads@2"
    "lattice_shear_forms@300"
    "lattice_throughput@10@1@10@1@1"
    "lattice_time_step@${PROJECT_SOURCE_DIR}/cases/verification/confined_bar.toml@1@40"
    "lattice_vs_lammps@${PROJECT_BINARY_DIR}@${PROJECT_SOURCE_DIR}/cases/zhao2021/lgg_385.toml@20"
    "normal_spring_layouts@${PROJECT_SOURCE_DIR}/cases/zhao2021/lgg_385.toml@5@1"
    "shear_stencil_layouts@${PROJECT_SOURCE_DIR}/cases/zhao2021/lgg_385.toml@2@1")
foreach(entry ${SB_BENCH_SHORT_ARGS})
  string(REPLACE "@" ";" words "${entry}")
  list(POP_FRONT words bname)
  if(TARGET ${bname})
    add_test(NAME Bench.${bname}.RunsInShortMode COMMAND $<TARGET_FILE:${bname}> ${words})
    set_tests_properties(Bench.${bname}.RunsInShortMode PROPERTIES TIMEOUT 600 LABELS bench)
  endif()
endforeach()
