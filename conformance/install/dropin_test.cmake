# Driver of install.dropin (see CMakeLists.txt): an install into a scratch prefix leaves
# the system's headers alone, and an unchanged binary built against Mesa runs on PGL
# through pglrun at several rank counts, drawing Mesa's picture. Fails on the first step
# that fails.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(step_out "${out}" PARENT_SCOPE)
endfunction()

step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
file(GLOB libdirs LIST_DIRECTORIES true ${prefix}/lib ${prefix}/lib/*-linux-gnu)
list(GET libdirs 0 libdir)
foreach(f include/pgl/GL/gl.h include/pgl/GL/glu.h include/pgl/GL/osmesa.h
          include/pgl/GL/pgl.h bin/pglrun)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
foreach(name libOSMesa.so.8 libGL.so.1 libOpenGL.so.0 libGLU.so.1)
  if(NOT EXISTS ${libdir}/pgl/${name})
    message(FATAL_ERROR "no drop-in ${libdir}/pgl/${name}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/GL)
  message(FATAL_ERROR "the install made include/GL, which would shadow the system's headers")
endif()

# Headers: the prefix's include directory first on the path changes nothing for a
# program that does not ask for PGL; pkg-config's flags give PGL's.
step(${C_COMPILER} -I${prefix}/include -c ${SOURCE_DIR}/dropin/headers.c -o ${WORK_DIR}/h1.o)
set(ENV{PKG_CONFIG_PATH} ${libdir}/pkgconfig)
execute_process(COMMAND pkg-config --cflags pgl OUTPUT_VARIABLE cflags RESULT_VARIABLE rc
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config does not know pgl")
endif()
separate_arguments(cflags UNIX_COMMAND "${cflags}")
step(${C_COMPILER} -I${prefix}/include ${cflags} -DWANT_PGL -c ${SOURCE_DIR}/dropin/headers.c
     -o ${WORK_DIR}/h2.o)

# The binary: built against the system's Mesa, never against PGL.
step(${C_COMPILER} ${EXTRA_FLAGS} -std=c11 ${SOURCE_DIR}/dropin/dropin_app.c
     -o ${WORK_DIR}/dropin_app -lOSMesa -lGLU -lpng -ldl -lm)
step(${WORK_DIR}/dropin_app ${WORK_DIR}/mesa)
if(NOT step_out MATCHES "renderer=llvmpipe")
  message(FATAL_ERROR "the binary did not run on Mesa by itself: ${step_out}")
endif()

set(ENV{MPIRUN} ${MPIEXEC})
set(first "")
foreach(n 1 2 4)
  step(${prefix}/bin/pglrun --oversubscribe --allow-run-as-root -np ${n} --
       ${WORK_DIR}/dropin_app ${WORK_DIR}/pgl-np${n})
  if(NOT step_out MATCHES "renderer=PGL")
    message(FATAL_ERROR "pglrun at ${n} ranks did not run the binary on PGL: ${step_out}")
  endif()
  # An entry point PGL lacks (gluNewNurbsRenderer, until GLU's NURBS exist) records
  # GL_INVALID_OPERATION and names itself.
  if(NOT step_out MATCHES "errors_before=0x0 gluNewNurbsRenderer=0x502 message=gluNewNurbsRenderer: ")
    message(FATAL_ERROR "the stub did not answer as it should at ${n} ranks: ${step_out}")
  endif()
  math(EXPR last "${n} - 1")
  foreach(r RANGE ${last})
    set(png ${WORK_DIR}/pgl-np${n}-${r}.png)
    if(first STREQUAL "")
      set(first ${png})
    else()
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${first} ${png}
                      RESULT_VARIABLE same)
      if(NOT same EQUAL 0)
        message(FATAL_ERROR "${png} is not byte-identical to ${first}")
      endif()
    endif()
  endforeach()
endforeach()
# Against Mesa's picture of the same binary: smooth shading, lighting, fog and texture
# filtering leave the implementation a little freedom in colour (GL 1.1 2.1.1, 2.13.9);
# glDrawPixels' pixel is drawn by both.
step(${IMGCMP} --name dropin --out-dir ${WORK_DIR} --min-identical 0 --tolerance 2
     --min-within 99 ${WORK_DIR}/mesa-0.png ${first})
