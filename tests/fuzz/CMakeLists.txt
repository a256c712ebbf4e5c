# libFuzzer harnesses (README.md, "Sanitizers and fuzzing"); built only with -DSPECTRAL_FUZZ=ON and
# clang++. Every library of ours is then compiled with -fsanitize=fuzzer-no-link,address,undefined
# (cmake/Sanitize.cmake); the harnesses link libFuzzer's main. Corpora and dictionaries: corpus/.
set(_fuzz_targets scene_loader spectrum_csv ies obj_mesh spectrum_spec image_metrics)
add_custom_target(fuzzers)
foreach(_t ${_fuzz_targets})
  add_executable(fuzz_${_t} ${_t}_fuzz.cpp)
  target_link_libraries(fuzz_${_t} PRIVATE spectral_scene spectral_io spectral_core project_warnings)
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${_t} PRIVATE SPECTRAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzzers fuzz_${_t})
endforeach()
# The metrics' two sources only, not compare_lib (which would pull the renderer into the fuzz tree).
target_sources(fuzz_image_metrics PRIVATE ${PROJECT_SOURCE_DIR}/compare/lib/image_metrics.cpp
               ${PROJECT_SOURCE_DIR}/compare/lib/delta_e2000.cpp)
target_link_libraries(fuzz_image_metrics PRIVATE OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
