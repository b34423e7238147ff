# Tests. Each subfolder with a CMakeLists.txt is a group of its own (unit tests of one
# stage, image scenes against Mesa, error probes), owned and extended independently.
file(GLOB PGL_TEST_GROUPS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(group ${PGL_TEST_GROUPS})
  if(EXISTS ${group}/CMakeLists.txt)
    add_subdirectory(${group})
  endif()
endforeach()
