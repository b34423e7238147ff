# Unit tests of src/raster. The rasterizer sources are compiled into each test directly:
# raster_vs_mesa links libOSMesa, whose gl* symbols would clash with libpgl's.
file(GLOB PGL_RASTER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/raster/*.c)

add_executable(raster_coverage_test coverage_test.c ${PGL_RASTER_SOURCES})
target_include_directories(raster_coverage_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(raster_coverage_test PRIVATE m)
add_test(NAME raster_coverage COMMAND raster_coverage_test)
set_tests_properties(raster_coverage PROPERTIES LABELS unit)

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  set(PGL_RASTER_OSMESA PkgConfig::OSMESA)
else()
  find_library(PGL_RASTER_OSMESA OSMesa)
endif()
if(PGL_RASTER_OSMESA)
  add_executable(raster_vs_mesa raster_vs_mesa.c ${PGL_RASTER_SOURCES})
  target_include_directories(raster_vs_mesa PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(raster_vs_mesa PRIVATE ${PGL_RASTER_OSMESA} m)
  add_test(NAME raster_vs_mesa COMMAND raster_vs_mesa)
  # Under ASan, LeakSanitizer would blame libOSMesa's own allocations on this test.
  set_tests_properties(raster_vs_mesa PROPERTIES LABELS unit
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
else()
  message(STATUS "OSMesa not found: raster_vs_mesa is not built")
endif()

# Setup throughput on the benchmark's triangle mix; built, not run as a test.
add_executable(raster_bench raster_bench.c ${PGL_RASTER_SOURCES})
target_include_directories(raster_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(raster_bench PRIVATE m)
