# Samples and benchmarks: each subfolder with a CMakeLists.txt is one program.
file(GLOB PGL_SAMPLES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(sample ${PGL_SAMPLES})
  if(EXISTS ${sample}/CMakeLists.txt)
    add_subdirectory(${sample})
  endif()
endforeach()
