cmake_minimum_required(VERSION 3.25)
project(spectral_validation LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/Dependencies.cmake)
include(cmake/Sanitize.cmake)

# Warnings for our own code only; third-party headers are system includes.
add_library(project_warnings INTERFACE)
target_compile_options(project_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

add_subdirectory(spectral)
add_subdirectory(compare)

enable_testing()
add_subdirectory(tests)
if(NOT SPECTRAL_SANITIZE AND NOT SPECTRAL_FUZZ)  # timings of instrumented code mean nothing
  add_subdirectory(bench)
endif()
if(SPECTRAL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
