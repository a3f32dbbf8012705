# capnmm: 2D capillary water on convex polygon bodies (later NMM mechanics).
#
#   cmake -S . -B build && cmake --build build -j2 && ctest --test-dir build --output-on-failure
#
# Outputs: build/bin/capnmm (CLI), build/python/capnmm/ (Python package with _capnmm*.so).
cmake_minimum_required(VERSION 3.18)
project(capnmm VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo)" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries also end up inside the Python extension module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra)

set(CAPNMM_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
set(CAPNMM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/capnmm)

# The first python3 on PATH may be an interpreter without numpy: always use Debian's, unless the
# caller names another one explicitly (-DPython_EXECUTABLE=...).
if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module and tests")
endif()
set(PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "Same as Python_EXECUTABLE (legacy name)"
    FORCE)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Clipper 6.4 (libpolyclipping-dev): pkg-config first, plain find_library as a fallback.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(POLYCLIPPING QUIET IMPORTED_TARGET polyclipping)
endif()
if(TARGET PkgConfig::POLYCLIPPING)
  add_library(capnmm_polyclipping ALIAS PkgConfig::POLYCLIPPING)
else()
  find_path(POLYCLIPPING_INCLUDE_DIR clipper.hpp PATH_SUFFIXES polyclipping REQUIRED)
  find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
  add_library(capnmm_polyclipping INTERFACE)
  target_include_directories(capnmm_polyclipping INTERFACE ${POLYCLIPPING_INCLUDE_DIR})
  target_link_libraries(capnmm_polyclipping INTERFACE ${POLYCLIPPING_LIBRARY})
endif()

# One static library per pkg/ folder; each links only to the ones before it. CONFIGURE_DEPENDS
# re-runs the glob on every build and picks up new files.
function(capnmm_add_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pkg/${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

add_library(capnmm_core INTERFACE)
target_include_directories(capnmm_core INTERFACE ${CMAKE_SOURCE_DIR}/pkg)
target_link_libraries(capnmm_core INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_features(capnmm_core INTERFACE cxx_std_17)

capnmm_add_library(capnmm_geometry geometry capnmm_core)
capnmm_add_library(capnmm_cover cover capnmm_geometry)
capnmm_add_library(capnmm_integrator integrator capnmm_cover)
capnmm_add_library(capnmm_contact contact capnmm_geometry)
capnmm_add_library(capnmm_dynamics dynamics capnmm_integrator capnmm_contact)
capnmm_add_library(capnmm_capillary capillary capnmm_geometry capnmm_polyclipping)
capnmm_add_library(capnmm_io io capnmm_capillary nlohmann_json::nlohmann_json)
capnmm_add_library(capnmm_scene scene capnmm_dynamics capnmm_io)
capnmm_add_library(capnmm_skeleton skeleton capnmm_geometry)

# CLI: build/bin/capnmm
file(GLOB CAPNMM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pkg/cli/*.cpp)
add_executable(capnmm_cli ${CAPNMM_CLI_SOURCES})
target_link_libraries(capnmm_cli PRIVATE capnmm_io)
target_compile_definitions(capnmm_cli PRIVATE CAPNMM_VERSION="${PROJECT_VERSION}")
set_target_properties(capnmm_cli PROPERTIES OUTPUT_NAME capnmm RUNTIME_OUTPUT_DIRECTORY
                                                               ${CAPNMM_BIN_DIR})

# Python package: build/python/capnmm/{*.py, _capnmm*.so}
file(GLOB CAPNMM_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pkg/python/*.cpp)
pybind11_add_module(_capnmm MODULE NO_EXTRAS ${CAPNMM_MODULE_SOURCES})
target_link_libraries(_capnmm PRIVATE capnmm_scene capnmm_skeleton)
target_compile_definitions(_capnmm PRIVATE CAPNMM_VERSION="${PROJECT_VERSION}")
set_target_properties(_capnmm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CAPNMM_PYTHON_DIR})

file(GLOB CAPNMM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/capnmm/*.py)
set(CAPNMM_PY_OUTPUTS)
foreach(src IN LISTS CAPNMM_PY_SOURCES)
  get_filename_component(fname ${src} NAME)
  add_custom_command(
    OUTPUT ${CAPNMM_PYTHON_DIR}/${fname}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${CAPNMM_PYTHON_DIR}/${fname}
    DEPENDS ${src}
    COMMENT "Copying python/capnmm/${fname}")
  list(APPEND CAPNMM_PY_OUTPUTS ${CAPNMM_PYTHON_DIR}/${fname})
endforeach()
add_custom_target(capnmm_python_files ALL DEPENDS ${CAPNMM_PY_OUTPUTS})
add_dependencies(_capnmm capnmm_python_files)

enable_testing()
add_subdirectory(tests)
