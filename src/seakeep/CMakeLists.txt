# One library target per module (its folder's *.cpp); DEPS lists exactly what each module may use
# (STYLE.md B.2), so a forbidden #include fails to build.
function(seakeep_module name)
  cmake_parse_arguments(M "" "" "DEPS;EXTERNAL" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(seakeep_${name} ${sources})
  target_include_directories(seakeep_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(seakeep_${name} PUBLIC ${M_DEPS} ${M_EXTERNAL} PRIVATE seakeep_warnings)
  add_library(seakeep::${name} ALIAS seakeep_${name})
endfunction()

seakeep_module(core EXTERNAL Eigen3::Eigen)
target_link_libraries(seakeep_core PRIVATE PkgConfig::LAPACKE LAPACK::LAPACK)
seakeep_module(hull DEPS seakeep_core)
seakeep_module(linalg DEPS seakeep_core)
seakeep_module(mesh DEPS seakeep_core seakeep_hull)
seakeep_module(hydrostatics DEPS seakeep_core seakeep_mesh)
seakeep_module(hmatrix DEPS seakeep_core)
seakeep_module(influence DEPS seakeep_core seakeep_mesh seakeep_hmatrix)
seakeep_module(baseflow DEPS seakeep_core seakeep_mesh seakeep_hydrostatics seakeep_influence)
seakeep_module(freesurface DEPS seakeep_core seakeep_mesh seakeep_baseflow)
seakeep_module(frequency DEPS seakeep_core seakeep_mesh seakeep_influence seakeep_baseflow seakeep_freesurface seakeep_results seakeep_linalg
               seakeep_resistance)
seakeep_module(results DEPS seakeep_core)
seakeep_module(analytic DEPS seakeep_core)
seakeep_module(timedomain DEPS seakeep_core seakeep_mesh seakeep_influence seakeep_baseflow seakeep_freesurface)
seakeep_module(resistance DEPS seakeep_core seakeep_hull seakeep_mesh seakeep_influence seakeep_freesurface)
seakeep_module(motions DEPS seakeep_core seakeep_hydrostatics seakeep_results)
seakeep_module(spectra DEPS seakeep_core seakeep_results)
seakeep_module(strip DEPS seakeep_core seakeep_hull seakeep_mesh seakeep_hydrostatics seakeep_results)
seakeep_module(io DEPS seakeep_core seakeep_hull seakeep_mesh seakeep_hydrostatics seakeep_influence
               seakeep_baseflow seakeep_freesurface seakeep_results seakeep_frequency seakeep_motions seakeep_spectra
               seakeep_strip seakeep_timedomain seakeep_resistance
               EXTERNAL tomlplusplus::tomlplusplus netCDF::netcdf)
if(SEAKEEP_WITH_OPENMP)
  target_link_libraries(seakeep_core PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(seakeep_core PUBLIC SEAKEEP_WITH_OPENMP=1)
endif()
