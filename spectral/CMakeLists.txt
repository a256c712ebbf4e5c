# One library per layer; each globs its folder so a new concept is a new file, nothing more.
function(spectral_layer name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _src)  # a layer whose concepts are all headers so far
    set(_src ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${_src} "// ${name} has no compiled sources yet\n")
  endif()
  add_library(${name} STATIC ${_src})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE project_warnings)
endfunction()

# core + color: spectra, wavelengths, CIE data, colour spaces, RGB lift, IOR. No heavy deps.
spectral_layer(spectral_core core)
file(GLOB _color CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/color/*.cpp)
target_sources(spectral_core PRIVATE ${_color})
target_link_libraries(spectral_core PUBLIC fmt::fmt Imath::Imath)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/color/rgb2spec.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/color/rgb2spec.cmake)
endif()

# io: images in and out (OpenImageIO, OpenEXR), colour out through OpenColorIO, CSV.
spectral_layer(spectral_io io)
target_link_libraries(spectral_io PUBLIC spectral_core PRIVATE OpenEXR::OpenEXR spectral_ocio ${CMAKE_DL_LIBS})
# OpenImageIO (PNG/JPEG out, textures in) is a module of its own, loaded when a run needs it
# (io/image_plugin.h): a render that needs neither does not load its ~240 shared libraries.
add_library(spectral_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/io/oiio/oiio_module.cpp)
target_link_libraries(spectral_oiio PRIVATE OpenImageIO::OpenImageIO project_warnings)
set_target_properties(spectral_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin CXX_VISIBILITY_PRESET hidden)
add_dependencies(spectral_io spectral_oiio)
target_compile_definitions(spectral_io PRIVATE SPECTRAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# scene: the JSON scene file, geometry, meshes.
spectral_layer(spectral_scene scene)
# The light types and local models (models/lights, models/local) read their own scene-file keys:
# their .cpp files are the scene layer's, their headers the models layer's.
file(GLOB _model_types CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/lights/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/models/local/*.cpp)
target_sources(spectral_scene PRIVATE ${_model_types})
target_link_libraries(spectral_scene PUBLIC spectral_core spectral_io PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader)

# models: the illumination models, shared by every algorithm (header-mostly).
spectral_layer(spectral_models models)
target_link_libraries(spectral_models PUBLIC spectral_core spectral_scene)

# render: Embree intersection, TBB tiles, the integrators and the film.
spectral_layer(spectral_render render)
target_link_libraries(spectral_render PUBLIC spectral_models spectral_scene spectral_io PRIVATE embree TBB::tbb)

# raster: the scan-line path (tessellation, rasteriser, flat/Gouraud/Phong shading).
spectral_layer(spectral_raster raster)
target_link_libraries(spectral_raster PUBLIC spectral_render spectral_models spectral_scene spectral_io PRIVATE TBB::tbb)

# mpi: one frame shared among the processes of `mpirun` (optional: SPECTRAL_MPI; without it, or
# without mpirun, one process).
if(SPECTRAL_MPI)
  set(_mpi_backend mpi/process_group_mpi.cpp mpi/work_queue_mpi.cpp)
else()
  set(_mpi_backend mpi/process_group_single.cpp mpi/work_queue_single.cpp)
endif()
add_library(spectral_mpi STATIC mpi/process_group_common.cpp mpi/distributed_render.cpp ${_mpi_backend})
target_include_directories(spectral_mpi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spectral_mpi PUBLIC spectral_raster PRIVATE project_warnings fmt::fmt)
if(SPECTRAL_MPI)
  target_link_libraries(spectral_mpi PRIVATE MPI::MPI_CXX)
endif()

# radiosity: the finite-element radiosity solver (Embree for visibility, the raster layer to display).
spectral_layer(spectral_radiosity radiosity)
target_link_libraries(spectral_radiosity PUBLIC spectral_raster spectral_render spectral_models spectral_scene spectral_io
                      PRIVATE embree TBB::tbb nlohmann_json::nlohmann_json fmt::fmt)

# The command line.
file(GLOB _cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(spectral ${_cli})
target_link_libraries(spectral PRIVATE spectral_mpi spectral_radiosity spectral_raster spectral_render spectral_io spectral_scene spectral_core CLI11::CLI11
                      nlohmann_json::nlohmann_json project_warnings)
