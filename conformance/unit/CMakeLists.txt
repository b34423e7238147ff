# Unit tests of the pure stages: each subfolder is one stage's tests, every test labelled
# "unit" (`ctest -L unit`; the pure tests of other groups carry "unit" beside their own).
file(GLOB PGL_UNIT_GROUPS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(group ${PGL_UNIT_GROUPS})
  if(EXISTS ${group}/CMakeLists.txt)
    add_subdirectory(${group})
  endif()
endforeach()
