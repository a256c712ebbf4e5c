# One GoogleTest binary per folder of tests/ (tests/core → test_core, ...); a folder without
# *_test.cpp (tests/support: header-only builders, included as "tests/support/...") gets none.
include(GoogleTest)
file(GLOB _dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_dirs})
  if(IS_DIRECTORY ${_d})
    get_filename_component(_name ${_d} NAME)
    file(GLOB _src CONFIGURE_DEPENDS ${_d}/*_test.cpp)
    if(_src)
      add_executable(test_${_name} ${_src})
      target_link_libraries(test_${_name} PRIVATE spectral_radiosity spectral_raster spectral_render spectral_scene spectral_io spectral_core
                            GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json project_warnings)
      if(TARGET compare_lib)
        target_link_libraries(test_${_name} PRIVATE compare_lib)
      endif()
      target_compile_definitions(test_${_name} PRIVATE
        SPECTRAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPECTRAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
      gtest_discover_tests(test_${_name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()

# The report's browser test (tests/report/browser_test.sh): headless Chromium via playwright-core.
if(TARGET compare AND TARGET test_report)
  add_test(NAME report_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh
           $<TARGET_FILE:compare> $<TARGET_FILE:test_report> ${PROJECT_BINARY_DIR})
  set_tests_properties(report_browser PROPERTIES TIMEOUT 600)
endif()
if(TARGET compare AND TARGET test_compare)
  add_dependencies(test_compare compare spectral)  # compare_cli_test runs the program; compare bench runs spectral
endif()
if(TARGET glref AND TARGET test_opengl)
  add_dependencies(test_opengl glref compare)  # the OpenGL reference tests run glref
endif()
# cli_scene_test runs both programs on hostile scenes; cli_color_test and cli_ior_test run spectral.
if(TARGET test_scene)
  add_dependencies(test_scene spectral)
  if(TARGET compare)
    add_dependencies(test_scene compare)
  endif()
endif()
if(TARGET test_color)
  add_dependencies(test_color spectral)
endif()
if(TARGET test_robustness)
  add_dependencies(test_robustness spectral)  # the catalogue and the interruption test run the programs
  if(TARGET compare)
    add_dependencies(test_robustness compare)
  endif()
endif()

# The reference suite: every scene of refscenes/ rendered by ours and by POV-Ray, each held to
# the agreement its "compare" block states (compare exits 3 when a scene misses it).
if(TARGET compare)
  add_test(NAME refscenes_suite COMMAND $<TARGET_FILE:compare> suite ${PROJECT_SOURCE_DIR}/refscenes
           -o ${PROJECT_BINARY_DIR}/refscenes-report)
  set_tests_properties(refscenes_suite PROPERTIES TIMEOUT 900)
endif()

# The MPI render (tests/mpi/mpi_test.sh): K = 1, 2, 3 ranks bitwise identical to one
# process; a killed rank ends the job with an error and no output. Only in builds with MPI.
if(SPECTRAL_MPI AND TARGET spectral AND TARGET compare)
  find_program(MPIRUN_PROGRAM mpirun)
  if(MPIRUN_PROGRAM)
    add_test(NAME mpi_runs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_test.sh $<TARGET_FILE:spectral>
             $<TARGET_FILE:compare> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    set_tests_properties(mpi_runs PROPERTIES TIMEOUT 300)
  endif()
endif()
