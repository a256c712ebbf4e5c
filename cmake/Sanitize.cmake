# Instrumented build trees (README.md, "Sanitizers and fuzzing"):
#   -DSPECTRAL_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer on every target of ours
#                           (the whole test suite then runs instrumented; .ci/run does it in build-asan/).
#   -DSPECTRAL_FUZZ=ON      (with CMAKE_CXX_COMPILER=clang++) the same plus libFuzzer coverage, and the
#                           fuzz harnesses of tests/fuzz/. Third-party libraries stay uninstrumented.
option(SPECTRAL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SPECTRAL_FUZZ "Build the libFuzzer harnesses (tests/fuzz/); needs clang++" OFF)

set(_spectral_san_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
if(SPECTRAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPECTRAL_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  list(PREPEND _spectral_san_flags -fsanitize=fuzzer-no-link)
endif()
if(SPECTRAL_SANITIZE OR SPECTRAL_FUZZ)
  # -g1: line tables only, so reports name file:line without the cost of full debug info.
  add_compile_options(${_spectral_san_flags} -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPECTRAL_SANITIZE OR SPECTRAL_FUZZ)
  # Default options and the leak suppressions, baked into every target (see the template).
  set(_supp ${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp)
  file(READ ${_supp} SPECTRAL_LSAN_SUPPRESSIONS)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_supp})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/sanitizer_defaults.cpp.in
                 ${PROJECT_BINARY_DIR}/sanitizer_defaults.cpp @ONLY)
  add_library(spectral_sanitizer_defaults INTERFACE)
  target_sources(spectral_sanitizer_defaults INTERFACE ${PROJECT_BINARY_DIR}/sanitizer_defaults.cpp)
  link_libraries(spectral_sanitizer_defaults)
endif()
