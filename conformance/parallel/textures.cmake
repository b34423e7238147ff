# Partitioned streams with textures (issue 14, "Parallel"). Not yet included: the
# program needs the texture entry points in include/GL/gl.h. Switched on by one line at
# the end of CMakeLists.txt here:   include(${CMAKE_CURRENT_LIST_DIR}/textures.cmake)
pgl_parallel_program(textures_partitioned)
# The one-rank run draws every object with its textures; the others split them, at
# several rank counts and exchange settings, and must give the same bytes.
pgl_parallel_compare(textures_partitioned textures_partitioned split
  1 2 3 4 3,PGL_MESSAGE_SPANS=1 2,PGL_ROWS=strips 4,PGL_EXCHANGE_BYTES=4096
  3,PGL_TRANSPORT=messages 5,PGL_ROUTING=two-step,PGL_MESSAGE_SPANS=1)
