# Google Benchmark programs: every bench/*.cpp is one binary, build/bin/bench_<name>.
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_f ${_src})
  get_filename_component(_name ${_f} NAME_WE)
  add_executable(bench_${_name} ${_f})
  target_link_libraries(bench_${_name} PRIVATE spectral_radiosity spectral_raster spectral_render spectral_scene spectral_io spectral_core
                        benchmark::benchmark embree TBB::tbb project_warnings)
  target_compile_definitions(bench_${_name} PRIVATE SPECTRAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
