# Finds every dependency as Debian 12 ships it and repairs the two known packaging bugs.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Imath REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# kainjow mustache, header only (libkainjow-mustache-dev): the HTML report templates.
find_path(KAINJOW_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)

# Bug 1: OpenColorIO's config lives in /usr/share/cmake and computes an empty prefix,
# so its imported target points at /include and /lib. Build our own target from pkg-config.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
add_library(spectral_ocio INTERFACE)
target_link_libraries(spectral_ocio INTERFACE PkgConfig::OCIO)

# Bug 2: OpenImageIO's target lists /usr/include/opencv4, which does not exist without OpenCV.
foreach(_t OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_t})
    get_target_property(_inc ${_t} INTERFACE_INCLUDE_DIRECTORIES)
    if(_inc)
      list(FILTER _inc EXCLUDE REGEX "opencv4")
      set_target_properties(${_t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_inc}")
    endif()
  endif()
endforeach()

# MPI (optional, README.md "Scaling out"): `mpirun -np K spectral render …` shares a frame's
# tiles among K processes. Debian's openmpi-bin + libopenmpi-dev; off, or not found: one process.
option(SPECTRAL_MPI "render across processes with MPI when launched by mpirun" ON)
if(SPECTRAL_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "MPI not found: spectral renders in one process (install libopenmpi-dev for mpirun)")
    set(SPECTRAL_MPI OFF)
  endif()
endif()
