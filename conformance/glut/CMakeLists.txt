# GLUT programs of the project's own, each built twice from one source: against freeglut
# on the system's Mesa (libglut, libGLU, libGL, the system headers) and against PGL's
# GLUT (libpgl, include/GL/glut.h). run_glut.sh drives the freeglut build under Xvfb
# with xdotool and PGL's by PGL_GLUT_EVENTS at 1, 2 and 4 ranks, and compares the
# pictures: ranks byte for byte, PGL against Mesa by imgcmp. The freeglut build is then
# run unchanged on PGL too (libpgl under the names it was linked with) and must give
# the PGL build's picture.
#
#   pgl_add_glut_test(<name> SOURCE <file.c> TITLE <window title>
#                     XDO <xdotool arguments> EVENTS <PGL_GLUT_EVENTS script>
#                     [COMPARE <imgcmp thresholds>...])
# The script's events are separated by '|' here (a ';' would split the CMake argument);
# run_glut.sh turns them into lines.
include(${PROJECT_SOURCE_DIR}/conformance/scenes/sides.cmake) # PGL_SCENE_LAUNCH
find_library(PGL_FREEGLUT_LIBRARY NAMES glut)
find_library(PGL_MESA_GL_LIBRARY NAMES GL)
find_library(PGL_MESA_GLU_FOR_GLUT NAMES GLU)
find_program(PGL_XVFB_FOR_GLUT Xvfb)
find_program(PGL_XDOTOOL_FOR_GLUT xdotool)
if(NOT PGL_FREEGLUT_LIBRARY OR NOT PGL_MESA_GL_LIBRARY OR NOT PGL_MESA_GLU_FOR_GLUT
   OR NOT PGL_MESA_OSMESA_LIBRARY)
  message(STATUS "glut: no freeglut or Mesa libGL, the GLUT comparisons are not built")
  return()
endif()

# Unit tests of GLUT's pure parts, against PGL only.
add_executable(glut_script_test script_test.c)
target_link_libraries(glut_script_test PRIVATE pgl_core)
add_test(NAME glut.script COMMAND glut_script_test)
set_tests_properties(glut.script PROPERTIES LABELS glut TIMEOUT 60)
add_executable(glut_wire_test wire_test.c)
target_link_libraries(glut_wire_test PRIVATE pgl_core)
add_test(NAME glut.wire_resize COMMAND glut_wire_test)
set_tests_properties(glut.wire_resize PROPERTIES LABELS glut TIMEOUT 60)

# GLUT's behaviour that only a script can show (api_test.c), at 1 and 2 ranks.
add_executable(glut_api_test api_test.c)
target_link_libraries(glut_api_test PRIVATE pgl)
foreach(p 1 2)
  string(REPLACE "N" "${p}" api_launch "${PGL_SCENE_LAUNCH}")
  separate_arguments(api_launch)
  add_test(NAME glut.api.p${p} COMMAND ${api_launch} $<TARGET_FILE:glut_api_test>)
  set_tests_properties(glut.api.p${p} PROPERTIES LABELS glut TIMEOUT 120
    ENVIRONMENT "PGL_GLUT_EVENTS=0 key A ctrl\;0 keyup a\;0 special up\;0 specialup f12\;0 motion 7 8\;0 mouse left down 9 10\;0 motion 11 12\;0 mouse left up 11 12\;0 wheel -1 3 4\;0 entry left\;1 menu right 2 2\;1 menu right 3\;2 reshape 90 70\;40 close"
    PASS_REGULAR_EXPRESSION "glut api: all checks passed")
endforeach()

# The script parser reads an environment variable or a file: fuzzed like the stream's
# readers (clang's libFuzzer with ASan and UBSan, a bounded run as a test).
find_program(PGL_GLUT_CLANG NAMES clang clang-14)
if(PGL_GLUT_CLANG)
  set(fuzz_out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_script)
  add_custom_command(OUTPUT ${fuzz_out}
    COMMAND ${PGL_GLUT_CLANG} -std=c11 -g -O1 -Wall -Wextra -Werror
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${PROJECT_SOURCE_DIR}/src -I${PROJECT_SOURCE_DIR}/include
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_script.c ${PROJECT_SOURCE_DIR}/src/glut/script.c
            -o ${fuzz_out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_script.c ${PROJECT_SOURCE_DIR}/src/glut/script.c
            ${PROJECT_SOURCE_DIR}/src/glut/script.h
    COMMENT "libFuzzer harness fuzz_script")
  add_custom_target(glut_fuzz_script_build ALL DEPENDS ${fuzz_out})
  add_test(NAME fuzz.glut_script COMMAND ${fuzz_out} -runs=300000 -max_total_time=15
           -rss_limit_mb=1024 -seed=1 -print_final_stats=1)
  set_tests_properties(fuzz.glut_script PROPERTIES LABELS "fuzz;glut" TIMEOUT 120)
endif()

function(pgl_add_glut_test name)
  cmake_parse_arguments(G "" "SOURCE;TITLE;XDO;EVENTS" "COMPARE" ${ARGN})
  get_filename_component(stem ${G_SOURCE} NAME_WE)
  if(NOT TARGET glut_${stem}_mesa)
    add_executable(glut_${stem}_mesa ${G_SOURCE})
    target_link_libraries(glut_${stem}_mesa PRIVATE scene_png ${PGL_FREEGLUT_LIBRARY}
                          ${PGL_MESA_GLU_FOR_GLUT} ${PGL_MESA_GL_LIBRARY} m)
    if(PGL_SANITIZE)
      target_compile_options(glut_${stem}_mesa PRIVATE -fno-sanitize=all)
      target_link_options(glut_${stem}_mesa PRIVATE -fno-sanitize=all)
    endif()
    add_executable(glut_${stem}_pgl ${G_SOURCE})
    target_link_libraries(glut_${stem}_pgl PRIVATE scene_png pgl m)
  endif()
  if(NOT PGL_XVFB_FOR_GLUT OR NOT PGL_XDOTOOL_FOR_GLUT)
    return()
  endif()
  add_test(NAME glut.${name}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_glut.sh ${name}
            ${CMAKE_CURRENT_BINARY_DIR}/out/${name}
            $<TARGET_FILE:glut_${stem}_mesa> $<TARGET_FILE:glut_${stem}_pgl>
            $<TARGET_FILE:imgcmp> "${G_TITLE}" "${G_XDO}" "${G_EVENTS}"
            "${PGL_SCENE_LAUNCH}" "1 2 4" ${G_COMPARE})
  set_tests_properties(glut.${name} PROPERTIES LABELS glut TIMEOUT 600 RESOURCE_LOCK xvfb)
  if(NOT PGL_SANITIZE)
    # A sanitized libpgl cannot serve an unsanitized binary (the sanitizer's runtime
    # must load first), so the freeglut binary runs on PGL only in plain builds.
    set_tests_properties(glut.${name} PROPERTIES ENVIRONMENT PGL_GLUT_DROPIN_LIB=$<TARGET_FILE:pgl>)
  endif()
endfunction()

# A lit object turned by arrow keys, a mouse drag and zoom keys, lighting switched off
# and on, flat shading: the same keys through xdotool and through the script.
pgl_add_glut_test(keys SOURCE keys.c TITLE "glut keys"
  XDO "key Left Left Up plus s mousemove 60 50 mousedown 1 mousemove 90 70 mouseup 1 key l l mousemove 40 30 click 2 key p"
  EVENTS "0 special left|0 special left|0 special up|0 key +|0 key s|0 motion 60 50|0 mouse left down 60 50|0 motion 90 70|0 mouse left up 90 70|0 key l|0 key l|0 motion 40 30|0 mouse middle down 40 30|0 mouse middle up 40 30|0 key p")

# A fog mode chosen twice from a right-button menu: freeglut's menu is pressed open at
# the pointer and released on an item by xdotool (items measured on freeglut 3.4 under
# Xvfb: 25 pixels apart, the first centred 13 below the pointer); PGL's choice is the
# scripted "menu" event. (freeglut's submenus do not open reliably under Xvfb, so the
# submenu path is held by PGL's own glut.menu_path test.)
pgl_add_glut_test(fog_menu SOURCE fog_menu.c TITLE "glut fog menu"
  XDO "mousemove 100 60 mousedown 3 sleep 0.3 mousemove 150 123 sleep 0.3 mouseup 3 sleep 0.3 mousemove 100 60 mousedown 3 sleep 0.3 mousemove 150 98 sleep 0.3 mouseup 3 sleep 0.3 key p"
  EVENTS "0 menu right 3|0 menu right 2|0 key p")

# Idle animation handing over to a chain of timers, no input: PGL runs it on the clock
# broadcast from rank 0 (no script), freeglut on its own.
pgl_add_glut_test(timers SOURCE timers.c TITLE "glut timers" XDO "" EVENTS "")

# Every shape, solid and lit, then wire and unlit: freeglut's shapes against PGL's.
# Solid: PGL computes the polyhedra's normals where freeglut keeps rounded decimal
# tables, so a last bit may differ and move a lit colour by 1 at a few pixels (3 of
# 120000 measured); coverage may not differ. Wire is compared unlit: PGL finds the
# polyhedra's faces itself and draws them in another order than freeglut, so where two
# faces' loops draw one edge the lit colour shows which came first.
pgl_add_glut_test(shapes_solid SOURCE shapes.c TITLE "glut shapes" XDO "key p"
  EVENTS "0 key p" COMPARE --min-identical 99.99 --tolerance 1 --min-within 100 --max-diff 1)
pgl_add_glut_test(shapes_wire SOURCE shapes.c TITLE "glut shapes" XDO "key w l p"
  EVENTS "0 key w|0 key l|0 key p")

# The bitmap fonts' metrics against freeglut's: heights, every width, string lengths.
add_executable(glut_font_metrics_mesa font_metrics.c)
target_link_libraries(glut_font_metrics_mesa PRIVATE ${PGL_FREEGLUT_LIBRARY} ${PGL_MESA_GL_LIBRARY})
if(PGL_SANITIZE)
  target_compile_options(glut_font_metrics_mesa PRIVATE -fno-sanitize=all)
  target_link_options(glut_font_metrics_mesa PRIVATE -fno-sanitize=all)
endif()
add_executable(glut_font_metrics_pgl font_metrics.c)
target_link_libraries(glut_font_metrics_pgl PRIVATE pgl)
if(PGL_XVFB_FOR_GLUT)
  add_test(NAME glut.font_metrics
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_font_metrics.sh
            ${CMAKE_CURRENT_BINARY_DIR}/out/font_metrics
            $<TARGET_FILE:glut_font_metrics_mesa> $<TARGET_FILE:glut_font_metrics_pgl>)
  set_tests_properties(glut.font_metrics PROPERTIES LABELS glut TIMEOUT 120 RESOURCE_LOCK xvfb)
  if(NOT PGL_SANITIZE) # as above: the freeglut binary on a sanitized libpgl cannot load
    set_tests_properties(glut.font_metrics PROPERTIES ENVIRONMENT PGL_GLUT_DROPIN_LIB=$<TARGET_FILE:pgl>)
  endif()
endif()

# Bitmap text in every font against freeglut's. The glyphs are drawn with glBitmap at
# glRasterPos, which the pixels stage provides: until both are IMPLEMENTED in the entry
# table the picture cannot be made, and the test is not declared (said at configure).
file(STRINGS ${PROJECT_SOURCE_DIR}/src/api/entries.def pgl_bitmap_rows
     REGEX "PGL_ENTRY\\(GL, IMPLEMENTED, void, gl(Bitmap|RasterPos2i),")
list(LENGTH pgl_bitmap_rows pgl_bitmap_ready)
if(pgl_bitmap_ready EQUAL 2)
  # freeglut's glyph tables were made long ago from the X fonts of their day, and
  # Debian's current X fonts differ from them in a few glyphs: measured with the pixels
  # stage merged, 14 of 48000 pixels in three glyphs (the text leaves out the
  # apostrophe and grave accent, whose freeglut bitmaps sit at other offsets in the
  # proportional fonts). Not a GL rule: the font data's provenance.
  pgl_add_glut_test(text SOURCE text.c TITLE "glut text" XDO "key p" EVENTS "0 key p"
    COMPARE --min-identical 99.95 --tolerance 0 --min-within 99.95)
else()
  message(STATUS "glut: glBitmap or glRasterPos2i is still a stub, glut.text is not run")
endif()

# Keys typed into pgl-view's window drive the keys program on every rank (the viewer
# test: Xvfb, xdotool, a windowed pgl-view).
if(PGL_XVFB_FOR_GLUT AND PGL_XDOTOOL_FOR_GLUT AND TARGET pgl-view)
  foreach(p 2 3)
    add_test(NAME glut.viewer_keys.p${p}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_keys.sh
              ${CMAKE_CURRENT_BINARY_DIR}/out/viewer_keys_p${p} $<TARGET_FILE:glut_keys_pgl>
              $<TARGET_FILE:pgl-view> ${p})
    set_tests_properties(glut.viewer_keys.p${p} PROPERTIES LABELS glut TIMEOUT 300
      RESOURCE_LOCK xvfb)
  endforeach()
endif()
