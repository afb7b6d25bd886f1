# IceDEM: builds src_ice into the LAMMPS plugin icedemplugin.so, and the C++ unit tests.
#
# Point it at a LAMMPS install in one of two ways (docs/install.md):
#   -DLAMMPS_ROOT=<dir>   a directory holding include/lammps/pointers.h and liblammps.so
#                         (the PyPI wheel's package dir, or a CMake install prefix);
#                         or the src/ directory of a traditional-make build
#                         ('make mode=shared mpi': src/*.h, src/liblammps_mpi.so, src/lmp_mpi);
#   CMAKE_PREFIX_PATH     the standard find_package(LAMMPS) route of a source build.
# LAMMPS_EXECUTABLE names the matching lmp binary; its "-h" text gives the engine's
# version string and package list, which are checked here.
cmake_minimum_required(VERSION 3.20)
project(IceDEM VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ICEDEM_BUILD_TESTS "Build the GoogleTest unit tests of src_ice/core" ON)
set(LAMMPS_ROOT "" CACHE PATH "LAMMPS install (wheel package dir or install prefix)")
set(LAMMPS_EXECUTABLE "" CACHE FILEPATH "lmp binary of that LAMMPS install")
set(MPI_INCLUDE_DIR "" CACHE PATH "directory of mpi.h, when LAMMPS_ROOT has none")
set(ICEDEM_RUNTIME_LIBRARY_PATH "" CACHE PATH "extra library path needed to run lmp here (the wheel's MPICH)")

set(ICEDEM_MIN_LAMMPS_DATE 20230802)  # 2Aug2023: first stable release with the plugin API we use

# --- Locate the LAMMPS headers and library -------------------------------------------
if(LAMMPS_ROOT)
  find_path(LAMMPS_HEADER_DIR pointers.h
            PATHS "${LAMMPS_ROOT}/include/lammps" "${LAMMPS_ROOT}/src" "${LAMMPS_ROOT}" NO_DEFAULT_PATH)
  find_library(LAMMPS_LIBRARY NAMES lammps lammps_mpi
               PATHS "${LAMMPS_ROOT}" "${LAMMPS_ROOT}/lib" "${LAMMPS_ROOT}/lib64" "${LAMMPS_ROOT}/src"
               NO_DEFAULT_PATH)
  if(NOT LAMMPS_HEADER_DIR OR NOT LAMMPS_LIBRARY)
    message(FATAL_ERROR
      "IceDEM: LAMMPS_ROOT=${LAMMPS_ROOT} holds no include/lammps/pointers.h (or src/pointers.h) "
      "and liblammps.so.\n"
      "Install LAMMPS with its headers (cmake -DBUILD_SHARED_LIBS=on -DPKG_PLUGIN=on, then "
      "'cmake --install'), build it with 'make mode=shared mpi', or use the pinned wheel: "
      "'make venv'. See docs/install.md.")
  endif()
  add_library(icedem_lammps INTERFACE)
  target_include_directories(icedem_lammps INTERFACE "${LAMMPS_HEADER_DIR}")
  target_compile_definitions(icedem_lammps INTERFACE LAMMPS_SMALLBIG)
  target_link_libraries(icedem_lammps INTERFACE "${LAMMPS_LIBRARY}")
  if(MPI_INCLUDE_DIR)
    target_include_directories(icedem_lammps INTERFACE "${MPI_INCLUDE_DIR}")
  elseif(NOT EXISTS "${LAMMPS_HEADER_DIR}/mpi.h")
    # a traditional-make or hand-installed LAMMPS: the MPI it was built with is the one on PATH
    # (module load ...); MPI_CXX_COMPILER picks another
    find_package(MPI COMPONENTS CXX)
    if(MPI_CXX_FOUND)
      target_link_libraries(icedem_lammps INTERFACE MPI::MPI_CXX)
    endif()
  endif()
  if(NOT LAMMPS_EXECUTABLE)
    find_program(ICEDEM_FOUND_LMP NAMES lmp lmp_mpi
                 PATHS "${LAMMPS_ROOT}" "${LAMMPS_ROOT}/bin" "${LAMMPS_ROOT}/src" NO_DEFAULT_PATH)
    set(LAMMPS_EXECUTABLE "${ICEDEM_FOUND_LMP}")
  endif()
else()
  find_package(LAMMPS CONFIG)
  if(NOT LAMMPS_FOUND)
    message(FATAL_ERROR
      "IceDEM: no LAMMPS found. Give -DLAMMPS_ROOT=<install> or put the install prefix on "
      "CMAKE_PREFIX_PATH (or -DLAMMPS_DIR=<prefix>/lib/cmake/LAMMPS). LAMMPS must be built with "
      "-DBUILD_SHARED_LIBS=on -DPKG_PLUGIN=on and installed with its headers; see docs/install.md.")
  endif()
  add_library(icedem_lammps INTERFACE)
  target_link_libraries(icedem_lammps INTERFACE LAMMPS::lammps)
  if(NOT LAMMPS_EXECUTABLE AND TARGET LAMMPS::lmp)
    get_target_property(_lmp_cfg LAMMPS::lmp IMPORTED_CONFIGURATIONS)
    get_target_property(LAMMPS_EXECUTABLE LAMMPS::lmp IMPORTED_LOCATION_${_lmp_cfg})
  endif()
  if(NOT LAMMPS_EXECUTABLE)
    find_program(ICEDEM_FOUND_LMP NAMES lmp lmp_mpi PATHS "${LAMMPS_DIR}/../../../bin" NO_DEFAULT_PATH)
    set(LAMMPS_EXECUTABLE "${ICEDEM_FOUND_LMP}")
  endif()
endif()

# --- Ask the engine for its version and packages -------------------------------------
if(NOT LAMMPS_EXECUTABLE OR NOT EXISTS "${LAMMPS_EXECUTABLE}")
  message(FATAL_ERROR "IceDEM: cannot find the lmp binary of this LAMMPS; give -DLAMMPS_EXECUTABLE=<path>.")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env "LD_LIBRARY_PATH=${ICEDEM_RUNTIME_LIBRARY_PATH}:$ENV{LD_LIBRARY_PATH}"
                        "${LAMMPS_EXECUTABLE}" -h
                OUTPUT_VARIABLE _lmp_help ERROR_VARIABLE _lmp_err RESULT_VARIABLE _lmp_rc)
string(REGEX MATCH "Simulator - ([0-9]+ [A-Z][a-z][a-z] [0-9][0-9][0-9][0-9])" _m "${_lmp_help}")
if(NOT _m)
  message(FATAL_ERROR "IceDEM: '${LAMMPS_EXECUTABLE} -h' did not report a LAMMPS version "
                      "(exit ${_lmp_rc}): ${_lmp_err}")
endif()
set(ICEDEM_LAMMPS_VERSION "${CMAKE_MATCH_1}")
string(REGEX MATCH "([0-9]+) ([A-Z][a-z][a-z]) ([0-9]+)" _m "${ICEDEM_LAMMPS_VERSION}")
set(_day ${CMAKE_MATCH_1})
set(_mon ${CMAKE_MATCH_2})
set(_year ${CMAKE_MATCH_3})
list(FIND "Jan;Feb;Mar;Apr;May;Jun;Jul;Aug;Sep;Oct;Nov;Dec" "${_mon}" _mon_index)
math(EXPR _date "${_year} * 10000 + (${_mon_index} + 1) * 100 + ${_day}")
if(_date LESS ICEDEM_MIN_LAMMPS_DATE)
  message(FATAL_ERROR
    "IceDEM: LAMMPS ${ICEDEM_LAMMPS_VERSION} at ${LAMMPS_EXECUTABLE} is too old; IceDEM needs "
    "LAMMPS 2Aug2023 or newer with the PLUGIN, BPM and GRANULAR packages. Use the pinned wheel "
    "('make venv', lammps==2025.7.22.4.0) or build a current stable release from source "
    "('make cluster-lammps', docs/install.md).")
endif()
if(NOT _lmp_help MATCHES "[ \n]PLUGIN[ \n]")
  message(FATAL_ERROR
    "IceDEM: LAMMPS ${ICEDEM_LAMMPS_VERSION} at ${LAMMPS_EXECUTABLE} was built without the PLUGIN "
    "package, so it cannot load icedemplugin.so. Rebuild it with -DPKG_PLUGIN=on "
    "-DBUILD_SHARED_LIBS=on, or use the pinned wheel ('make venv').")
endif()
foreach(_pkg BPM GRANULAR)
  if(NOT _lmp_help MATCHES "[ \n]${_pkg}[ \n]")
    message(WARNING "IceDEM: LAMMPS lacks the ${_pkg} package; decks that use fix nve/bpm/sphere "
                    "or atom_style bpm/sphere will not run.")
  endif()
endforeach()
message(STATUS "IceDEM: building against LAMMPS ${ICEDEM_LAMMPS_VERSION} (${LAMMPS_EXECUTABLE})")

# --- The plugin ------------------------------------------------------------------------
file(GLOB ICEDEM_STYLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src_ice/lammps/*.cpp)
add_library(icedemplugin MODULE ${ICEDEM_STYLE_SOURCES})
target_include_directories(icedemplugin PRIVATE ${CMAKE_SOURCE_DIR}/src_ice)
target_compile_definitions(icedemplugin PRIVATE ICEDEM_LAMMPS_VERSION="${ICEDEM_LAMMPS_VERSION}")
target_compile_options(icedemplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
# error messages name the source file as LAMMPS's own do, relative to the source tree
# (src_ice/lammps/x.cpp), not by the build machine's absolute path
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=" ICEDEM_HAVE_MACRO_PREFIX_MAP)
if(ICEDEM_HAVE_MACRO_PREFIX_MAP)
  target_compile_options(icedemplugin PRIVATE "-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=")
endif()
target_link_libraries(icedemplugin PRIVATE icedem_lammps)
set_target_properties(icedemplugin PROPERTIES PREFIX "" SUFFIX ".so")

# --- C++ unit tests of the engine-free core ------------------------------------------
if(ICEDEM_BUILD_TESTS)
  find_package(GTest)
  if(GTest_FOUND)
    enable_testing()
    file(GLOB ICEDEM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/core/*.cpp)
    if(ICEDEM_CORE_TESTS)
      add_executable(icedem_core_tests ${ICEDEM_CORE_TESTS})
      target_include_directories(icedem_core_tests PRIVATE ${CMAKE_SOURCE_DIR}/src_ice)
      target_compile_options(icedem_core_tests PRIVATE -Wall -Wextra)
      target_link_libraries(icedem_core_tests PRIVATE GTest::gtest_main)
      include(GoogleTest)
      gtest_discover_tests(icedem_core_tests)
    endif()
  else()
    message(WARNING "IceDEM: GoogleTest not found (apt-get install libgtest-dev); core tests are skipped.")
  endif()
endif()

# --- IceDEM for LIGGGHTS (docs/liggghts.md): the launcher ice-liggghts, built beside the plugin only
# where Debian's LIGGGHTS is installed ('make liggghts' builds it alone, without LAMMPS).
option(ICEDEM_BUILD_LIGGGHTS "Build ice-liggghts when LIGGGHTS is found" ON)
if(ICEDEM_BUILD_LIGGGHTS)
  add_subdirectory(src_ice/liggghts)
endif()
