# Every tests/unit/<module>/test_*.cpp and tests/validation/<case>/test_*.cpp is its own test
# program; the folder gives the CTest label (unit / validation).
set(SEAKEEP_ALL_LIBS seakeep_io seakeep_resistance seakeep_strip seakeep_spectra seakeep_motions seakeep_results seakeep_baseflow seakeep_freesurface seakeep_frequency seakeep_timedomain seakeep_hydrostatics
    seakeep_mesh seakeep_hull seakeep_influence seakeep_analytic seakeep_core)
set(SEAKEEP_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Test programs write their scratch files under the build tree (TMPDIR), not the machine's /tmp:
# they go with the build folder and a failed test's files stay there to be read.
set(SEAKEEP_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${SEAKEEP_TEST_TMPDIR})

function(seakeep_add_test_programs tier)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/test_*.cpp)
  foreach(file ${files})
    get_filename_component(stem ${file} NAME_WE)
    get_filename_component(dir ${file} DIRECTORY)
    get_filename_component(group ${dir} NAME)
    set(target ${tier}_${group}_${stem})
    add_executable(${target} ${file})
    # A test of module M links seakeep_M (and through it what M may use); others link everything.
    if(TARGET seakeep_${group})
      set(libs seakeep_${group})
    else()
      set(libs ${SEAKEEP_ALL_LIBS})
    endif()
    target_link_libraries(${target} PRIVATE ${libs} GTest::gtest GTest::gtest_main seakeep_warnings)
    target_compile_definitions(${target} PRIVATE SEAKEEP_TEST_DATA_DIR="${SEAKEEP_TEST_DATA_DIR}"
                               SEAKEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${tier} ENVIRONMENT "TMPDIR=${SEAKEEP_TEST_TMPDIR}")
  endforeach()
endfunction()

seakeep_add_test_programs(unit)
if(SEAKEEP_BUILD_VALIDATION)
  seakeep_add_test_programs(validation)
endif()
add_subdirectory(cli)
