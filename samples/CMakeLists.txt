# Samples and benchmarks: each subfolder with a CMakeLists.txt is one program.
# The top level enables testing only after adding this folder; the samples' smoke
# tests need it on before they are declared.
if(PGL_BUILD_TESTS)
  enable_testing()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/samples.cmake)
file(GLOB PGL_SAMPLES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(sample ${PGL_SAMPLES})
  if(EXISTS ${sample}/CMakeLists.txt)
    add_subdirectory(${sample})
  endif()
endforeach()
