# Every bench/<module>/bench_*.cpp is one Google Benchmark program; *_convergence.cpp programs
# and *_sweeps.cpp programs print the tables and data of docs/validation.md.
set(libs seakeep_io seakeep_resistance seakeep_frequency seakeep_linalg seakeep_timedomain seakeep_freesurface seakeep_strip seakeep_spectra seakeep_motions seakeep_results seakeep_baseflow seakeep_hydrostatics
    seakeep_mesh seakeep_hull seakeep_influence seakeep_analytic seakeep_core)
file(GLOB_RECURSE files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(file ${files})
  get_filename_component(stem ${file} NAME_WE)
  add_executable(${stem} ${file})
  target_link_libraries(${stem} PRIVATE ${libs} benchmark::benchmark seakeep_warnings)
endforeach()
file(GLOB_RECURSE tables CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_convergence.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_sweeps.cpp)
foreach(file ${tables})
  get_filename_component(stem ${file} NAME_WE)
  add_executable(${stem} ${file})
  target_link_libraries(${stem} PRIVATE ${libs} seakeep_warnings)
endforeach()
