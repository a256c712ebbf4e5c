# compare: POV-Ray translation and runs, image metrics, HTML reports, the compare CLI.
file(GLOB _lib CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
if(_lib)
  add_library(compare_lib STATIC ${_lib})
  target_include_directories(compare_lib PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
  target_link_libraries(compare_lib PUBLIC spectral_radiosity spectral_raster spectral_render spectral_scene spectral_io spectral_core
                        PRIVATE OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json project_warnings)
  target_compile_definitions(compare_lib PRIVATE SPECTRAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  if(_cli)
    add_executable(compare ${_cli})
    target_link_libraries(compare PRIVATE compare_lib spectral_mpi CLI11::CLI11 project_warnings)
  endif()
endif()

# glref: the OpenGL 1.x fixed-function reference (OSMesa, Mesa's llvmpipe), a program of its own
# that compare runs like POV-Ray. It links OSMesa and OpenImageIO, nothing of ours.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(glref ${CMAKE_CURRENT_SOURCE_DIR}/glref/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/glref/gl_scene_reader.cpp)
target_link_libraries(glref PRIVATE PkgConfig::OSMESA OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json project_warnings)
if(TARGET compare)
  add_dependencies(compare glref)  # compare runs it (next to itself in bin/)
endif()
