# glut_spin: a classic GLUT program (idle animation, keys, drags, a menu)
# built unchanged against PGL's GLUT; driven from pgl-view or by PGL_GLUT_EVENTS.
pgl_sample_pgl_executable(glut_spin glut_spin.c)

# Smoke test only: three frames on the frame clock, written by PGL_OUTPUT.
pgl_sample_smoke_test(sample.glut_spin OUTPUT glut_spin_2.ppm
  COMMAND ${CMAKE_COMMAND} -E env PGL_GLUT_FRAMES=3 PGL_OUTPUT=glut_spin_%d.ppm
          "PGL_GLUT_EVENTS=1 menu right 3" $<TARGET_FILE:glut_spin>)
