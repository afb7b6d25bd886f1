# IceDEM for LIGGGHTS: the launcher ice-liggghts (docs/liggghts.md), against Debian's LIGGGHTS 3.8
# (packages liggghts and libliggghts-dev) and the Open MPI it was built with.
#
# Two ways in:
#   standalone    cmake -S src_ice/liggghts -B build-liggghts   ('make liggghts'; no LAMMPS needed);
#                 a missing LIGGGHTS is an error
#   subdirectory  the top-level CMakeLists.txt adds it when LIGGGHTS is found; otherwise it says so
#                 and builds the LAMMPS plugin alone
# LIGGGHTS_INCLUDE_DIR, LIGGGHTS_LIBRARY and ICEDEM_LIGGGHTS_MPICXX select another install.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(IceDEM_LIGGGHTS VERSION 0.1.0 LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  set(_icedem_liggghts_standalone TRUE)
else()
  set(_icedem_liggghts_standalone FALSE)
endif()
get_filename_component(ICEDEM_SRC_ICE "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

find_path(LIGGGHTS_INCLUDE_DIR modify.h PATHS /usr/include/liggghts PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
find_program(ICEDEM_LIGGGHTS_MPICXX NAMES mpicxx.openmpi)
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY OR NOT ICEDEM_LIGGGHTS_MPICXX
   OR NOT EXISTS "${LIGGGHTS_INCLUDE_DIR}/fix_gravity.h")
  string(CONCAT _why "IceDEM: LIGGGHTS not found (headers: ${LIGGGHTS_INCLUDE_DIR}, library: ${LIGGGHTS_LIBRARY}, "
           "Open MPI: ${ICEDEM_LIGGGHTS_MPICXX}); install Debian's packages with 'make liggghts' "
           "(apt-get install liggghts libliggghts-dev), see docs/install.md")
  if(_icedem_liggghts_standalone)
    message(FATAL_ERROR "${_why}")
  endif()
  message(STATUS "${_why}; ice-liggghts is not built")
  return()
endif()

# the Open MPI LIGGGHTS was built with (not the LAMMPS wheel's MPICH)
execute_process(COMMAND "${ICEDEM_LIGGGHTS_MPICXX}" --showme:incdirs OUTPUT_VARIABLE _mpi_inc
                OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND "${ICEDEM_LIGGGHTS_MPICXX}" --showme:libdirs OUTPUT_VARIABLE _mpi_libdir
                OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(_mpi_inc)
separate_arguments(_mpi_libdir)
find_library(ICEDEM_LIGGGHTS_MPI_LIBRARY NAMES mpi PATHS ${_mpi_libdir} NO_DEFAULT_PATH)
if(NOT ICEDEM_LIGGGHTS_MPI_LIBRARY)
  message(FATAL_ERROR "IceDEM: no libmpi under '${_mpi_libdir}' (from ${ICEDEM_LIGGGHTS_MPICXX} --showme:libdirs)")
endif()

file(GLOB ICEDEM_LIGGGHTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ice-liggghts ${ICEDEM_LIGGGHTS_SOURCES})
target_include_directories(ice-liggghts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ICEDEM_SRC_ICE})
target_include_directories(ice-liggghts SYSTEM PRIVATE "${LIGGGHTS_INCLUDE_DIR}" ${_mpi_inc})
# OMPI_SKIP_MPICXX: LIGGGHTS's headers include mpi.h; its C++ bindings are not used
target_compile_definitions(ice-liggghts PRIVATE OMPI_SKIP_MPICXX LAMMPS_SMALLBIG)
target_compile_options(ice-liggghts PRIVATE -Wall -Wextra -Wno-unused-parameter)
include(CheckCXXCompilerFlag)
get_filename_component(_icedem_root "${ICEDEM_SRC_ICE}/.." ABSOLUTE)
check_cxx_compiler_flag("-fmacro-prefix-map=${_icedem_root}/=" ICEDEM_LIGGGHTS_HAVE_MACRO_PREFIX_MAP)
if(ICEDEM_LIGGGHTS_HAVE_MACRO_PREFIX_MAP)
  target_compile_options(ice-liggghts PRIVATE "-fmacro-prefix-map=${_icedem_root}/=")
endif()
target_link_libraries(ice-liggghts PRIVATE "${LIGGGHTS_LIBRARY}" "${ICEDEM_LIGGGHTS_MPI_LIBRARY}" ${CMAKE_DL_LIBS})
# ENABLE_EXPORTS (-rdynamic): the launcher exports its symbols, so definitions it makes of engine
# functions take precedence over the library's (docs/liggghts.md)
set_target_properties(ice-liggghts PROPERTIES ENABLE_EXPORTS ON
                      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
install(TARGETS ice-liggghts RUNTIME DESTINATION bin)
message(STATUS "IceDEM: building ice-liggghts against LIGGGHTS at ${LIGGGHTS_LIBRARY}")
