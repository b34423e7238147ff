# Unit tests of src/texture's sampling, level of detail, environment and span texturing.
# The sources are compiled into each test directly: sample_vs_mesa links libOSMesa, whose
# gl* symbols would clash with libpgl's.
set(PGL_SRC ${PROJECT_SOURCE_DIR}/src)
set(PGL_TEXSAMPLE_SOURCES ${PGL_SRC}/texture/sample.c ${PGL_SRC}/texture/env.c
    ${PGL_SRC}/texture/shade.c ${PGL_SRC}/texture/texture.c)

add_executable(test_texture_sample test_sample.c ${PGL_TEXSAMPLE_SOURCES})
target_include_directories(test_texture_sample PRIVATE ${PGL_SRC})
target_link_libraries(test_texture_sample PRIVATE m)
add_test(NAME texture_sample.test_sample COMMAND test_texture_sample)
set_tests_properties(texture_sample.test_sample PROPERTIES LABELS unit)

# The same tests on the scalar code that machines without SSE2 compile (src/texture has
# SSE2 paths that must give the same values as the scalar ones).
add_executable(test_texture_sample_scalar test_sample.c ${PGL_TEXSAMPLE_SOURCES})
target_include_directories(test_texture_sample_scalar PRIVATE ${PGL_SRC})
target_compile_options(test_texture_sample_scalar PRIVATE -U__SSE2__)
target_link_libraries(test_texture_sample_scalar PRIVATE m)
add_test(NAME texture_sample.test_sample_scalar COMMAND test_texture_sample_scalar)
set_tests_properties(texture_sample.test_sample_scalar PROPERTIES LABELS unit)

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  set(PGL_TEXSAMPLE_OSMESA PkgConfig::OSMESA)
else()
  find_library(PGL_TEXSAMPLE_OSMESA OSMesa)
endif()
if(PGL_TEXSAMPLE_OSMESA)
  file(GLOB PGL_TEXSAMPLE_RASTER CONFIGURE_DEPENDS ${PGL_SRC}/raster/*.c)
  add_executable(sample_vs_mesa sample_vs_mesa.c ${PGL_TEXSAMPLE_SOURCES} ${PGL_TEXSAMPLE_RASTER})
  target_include_directories(sample_vs_mesa PRIVATE ${PGL_SRC})
  target_link_libraries(sample_vs_mesa PRIVATE ${PGL_TEXSAMPLE_OSMESA} m)
  add_test(NAME texture_sample.vs_mesa COMMAND sample_vs_mesa)
  add_executable(sample_vs_mesa_scalar sample_vs_mesa.c ${PGL_TEXSAMPLE_SOURCES}
                 ${PGL_TEXSAMPLE_RASTER})
  target_include_directories(sample_vs_mesa_scalar PRIVATE ${PGL_SRC})
  target_compile_options(sample_vs_mesa_scalar PRIVATE -U__SSE2__)
  target_link_libraries(sample_vs_mesa_scalar PRIVATE ${PGL_TEXSAMPLE_OSMESA} m)
  add_test(NAME texture_sample.vs_mesa_scalar COMMAND sample_vs_mesa_scalar)
  # Under ASan, LeakSanitizer would blame libOSMesa's own allocations on these tests.
  set_tests_properties(texture_sample.vs_mesa texture_sample.vs_mesa_scalar PROPERTIES
    LABELS unit ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
else()
  message(STATUS "OSMesa not found: texture_sample.vs_mesa is not built")
endif()

# Span texturing throughput; built, not run as a test.
add_executable(texture_bench texture_bench.c ${PGL_TEXSAMPLE_SOURCES})
target_include_directories(texture_bench PRIVATE ${PGL_SRC})
target_link_libraries(texture_bench PRIVATE m)
