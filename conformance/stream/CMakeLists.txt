# The image stream: codec round trips (pure), the protocol against hostile peers, and
# end-to-end runs of real MPI jobs streaming to pgl-view, under Xvfb when it is there.
add_executable(stream_test_codec test_codec.c)
target_link_libraries(stream_test_codec PRIVATE pgl pgl_wire m)
add_test(NAME stream.codec COMMAND stream_test_codec)
set_tests_properties(stream.codec PROPERTIES LABELS "stream;unit" TIMEOUT 300)

foreach(t garbage_client garbage_server)
  add_executable(stream_${t} ${t}.c)
  target_link_libraries(stream_${t} PRIVATE pgl_wire)
endforeach()

# End to end: needs the spin sample (the job) and pgl-view; the window test needs Xvfb,
# xdotool and ImageMagick (scripts/install-deps.sh installs them).
if(TARGET spin)
  set(e2e ${CMAKE_CURRENT_SOURCE_DIR}/stream_e2e.sh)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/out)
  foreach(p 1 2 3 4)
    foreach(codec rle zlib lz4)
      add_test(NAME stream.roundtrip.p${p}.${codec}
        COMMAND bash ${e2e} roundtrip ${PROJECT_BINARY_DIR} ${work}/roundtrip-p${p}-${codec} ${p} ${codec})
      set_tests_properties(stream.roundtrip.p${p}.${codec} PROPERTIES LABELS stream TIMEOUT 180
        DEPENDS stream.codec)
    endforeach()
  endforeach()
  # Every pixel changes every frame: the ranks' reference rows are tested hardest.
  foreach(p 1 3)
    add_test(NAME stream.field.p${p}
      COMMAND bash ${e2e} field ${PROJECT_BINARY_DIR} ${work}/field-p${p} ${p} rle)
    set_tests_properties(stream.field.p${p} PROPERTIES LABELS stream TIMEOUT 180)
  endforeach()
  foreach(p 1 3)
    add_test(NAME stream.resize.p${p}
      COMMAND bash ${e2e} resize ${PROJECT_BINARY_DIR} ${work}/resize-p${p} ${p} rle)
    set_tests_properties(stream.resize.p${p} PROPERTIES LABELS stream TIMEOUT 180)
  endforeach()
  add_test(NAME stream.field.p2.lz4 COMMAND bash ${e2e} field ${PROJECT_BINARY_DIR} ${work}/field-p2-lz4 2 lz4)
  set_tests_properties(stream.field.p2.lz4 PROPERTIES LABELS stream TIMEOUT 180)
  add_test(NAME stream.hostile COMMAND bash ${e2e} hostile ${PROJECT_BINARY_DIR} ${work}/hostile 2)
  # The window tests and this one start an X server each: one at a time.
  set_tests_properties(stream.hostile PROPERTIES LABELS stream TIMEOUT 300 RESOURCE_LOCK xvfb)
  add_test(NAME stream.silent COMMAND bash ${e2e} silent ${PROJECT_BINARY_DIR} ${work}/silent 2)
  set_tests_properties(stream.silent PROPERTIES LABELS stream TIMEOUT 180)
  add_test(NAME stream.slow_viewer COMMAND bash ${e2e} slow ${PROJECT_BINARY_DIR} ${work}/slow 2)
  set_tests_properties(stream.slow_viewer PROPERTIES LABELS stream TIMEOUT 120)
  add_test(NAME stream.listen COMMAND bash ${e2e} listen ${PROJECT_BINARY_DIR} ${work}/listen 2)
  set_tests_properties(stream.listen PROPERTIES LABELS stream TIMEOUT 300)
  add_test(NAME stream.stats COMMAND bash ${e2e} stats ${PROJECT_BINARY_DIR} ${work}/stats 2)
  set_tests_properties(stream.stats PROPERTIES LABELS stream TIMEOUT 120)
  find_program(PGL_XVFB Xvfb)
  find_program(PGL_XDOTOOL xdotool)
  find_program(PGL_IMPORT import)
  if(PGL_XVFB AND PGL_XDOTOOL AND PGL_IMPORT)
    foreach(p 1 3)
      add_test(NAME stream.window.p${p} COMMAND bash ${e2e} window ${PROJECT_BINARY_DIR} ${work}/window-p${p} ${p})
      set_tests_properties(stream.window.p${p} PROPERTIES LABELS stream TIMEOUT 480
        RESOURCE_LOCK xvfb)
    endforeach()
  else()
    message(STATUS "stream: no Xvfb/xdotool/ImageMagick, the window tests are not run")
  endif()
endif()
