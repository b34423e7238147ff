# viewer: the interactive geometry viewer (viewer.c, OBJ reading in obj_mesh.c), its
# example mesh generated at build time (gen_wing.c), and its tests: the OBJ reader on
# good and hostile files (test_obj.c), a smoke run at 2 ranks, and a job turned, zoomed
# and ended from real pgl-view connections (viewer_stream.sh).

# The example meshes: the full one (about 250,000 triangles, ~12 MB, a quarter of a
# second to write) and a small one for the tests.
add_executable(gen_wing gen_wing.c)
target_link_libraries(gen_wing PRIVATE m)
set(VIEWER_WING_OBJ ${CMAKE_CURRENT_BINARY_DIR}/wing.obj)
set(VIEWER_WING_SMALL_OBJ ${CMAKE_CURRENT_BINARY_DIR}/wing_small.obj)
add_custom_command(OUTPUT ${VIEWER_WING_OBJ}
  COMMAND gen_wing ${VIEWER_WING_OBJ}
  DEPENDS gen_wing
  COMMENT "Generating the viewer's wing-and-body mesh")
add_custom_command(OUTPUT ${VIEWER_WING_SMALL_OBJ}
  COMMAND gen_wing ${VIEWER_WING_SMALL_OBJ} 0.2
  DEPENDS gen_wing
  COMMENT "Generating the viewer's small test mesh")
add_custom_target(viewer_meshes ALL DEPENDS ${VIEWER_WING_OBJ} ${VIEWER_WING_SMALL_OBJ})

add_library(viewer_obj STATIC obj_mesh.c)
target_include_directories(viewer_obj PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(viewer_obj PUBLIC m)

pgl_sample_pgl_executable(viewer viewer.c)
target_link_libraries(viewer PRIVATE viewer_obj)
target_compile_definitions(viewer PRIVATE VIEWER_DEFAULT_OBJ="${VIEWER_WING_OBJ}")
add_dependencies(viewer viewer_meshes)

pgl_sample_mesa_executable(viewer_mesa viewer.c obj_mesh.c)
if(TARGET viewer_mesa)
  target_include_directories(viewer_mesa PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(viewer_mesa PRIVATE VIEWER_DEFAULT_OBJ="${VIEWER_WING_OBJ}")
endif()

if(PGL_BUILD_TESTS)
  add_executable(viewer_test_obj test_obj.c)
  target_link_libraries(viewer_test_obj PRIVATE viewer_obj)
  add_test(NAME sample.viewer_obj COMMAND viewer_test_obj ${VIEWER_WING_SMALL_OBJ})
  set_tests_properties(sample.viewer_obj PROPERTIES LABELS sample TIMEOUT 120)

  # Two ranks, partitioned streams, the small mesh: a non-empty picture.
  pgl_sample_smoke_test(sample.viewer OUTPUT viewer_smoke.png
    COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root -np 2
            $<TARGET_FILE:viewer> --obj ${VIEWER_WING_SMALL_OBJ} --size 160 128
            --frames 3 --out viewer_smoke.png --report)
  set_tests_properties(sample.viewer PROPERTIES LABELS "sample;parallel")

  # A malformed file given to the program itself, on 2 ranks: every rank refuses it
  # before any collective call, names the file and the line, and the job exits 1.
  set(bad_obj ${CMAKE_CURRENT_BINARY_DIR}/malformed.obj)
  file(WRITE ${bad_obj} "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n")
  add_test(NAME sample.viewer_badobj
    COMMAND bash -c "out=$(timeout 60 \"$0\" --oversubscribe --allow-run-as-root -np 2 \"$1\" --obj \"$2\" 2>&1); rc=$?; echo \"$out\"; [ $rc = 1 ] && grep -q 'malformed.obj:4: face: vertex index 7 out of range' <<< \"$out\""
            ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:viewer> ${bad_obj})
  set_tests_properties(sample.viewer_badobj PROPERTIES LABELS "sample;parallel" TIMEOUT 90)

  add_test(NAME sample.viewer_stream
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_stream.sh $<TARGET_FILE:viewer>
            $<TARGET_FILE:pgl-view> ${VIEWER_WING_SMALL_OBJ}
            ${CMAKE_CURRENT_BINARY_DIR}/stream_test)
  set_tests_properties(sample.viewer_stream PROPERTIES LABELS "sample;stream;parallel"
                       TIMEOUT 240)
endif()
