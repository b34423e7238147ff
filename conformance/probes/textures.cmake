# The texturing error probe (GL 1.1 sections 3.8 and 6.1; issue 14). Not yet included:
# its PGL side needs the texture entry points in include/GL/gl.h. Switched on by one
# line at the end of CMakeLists.txt here:   include(${CMAKE_CURRENT_LIST_DIR}/textures.cmake)
# At 3 ranks too: texture objects live on every rank, errors must not differ.
pgl_add_probe(texture_errors RANKS 3)
