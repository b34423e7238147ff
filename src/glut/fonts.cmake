# GLUT's bitmap fonts (glut/fonts.h): tools/pcf_font.c converts the X bitmap fonts
# Debian ships, in their Unicode (ISO 10646) encoding (xfonts-base for 8x13 and 9x15,
# xfonts-75dpi for Times and Helvetica;
# scripts/install-deps.sh installs both) into glut_fonts.c in the build tree, compiled
# into libpgl. Without the font files the fonts are built empty (every glyph blank and
# zero wide), said at configure time.
add_executable(pgl_pcf_font ${PROJECT_SOURCE_DIR}/tools/pcf_font.c)
target_link_libraries(pgl_pcf_font PRIVATE ${ZLIB_LIBRARIES})
target_include_directories(pgl_pcf_font PRIVATE ${ZLIB_INCLUDE_DIRS})

set(PGL_X_FONT_DIRS /usr/share/fonts/X11/misc /usr/share/fonts/X11/75dpi)
set(pgl_glut_fonts
  pgl_glut_font_8x13 8x13.pcf.gz
  pgl_glut_font_9x15 9x15.pcf.gz
  pgl_glut_font_times_10 timR10.pcf.gz
  pgl_glut_font_times_24 timR24.pcf.gz
  pgl_glut_font_helvetica_10 helvR10.pcf.gz
  pgl_glut_font_helvetica_12 helvR12.pcf.gz
  pgl_glut_font_helvetica_18 helvR18.pcf.gz)
set(pgl_font_args "")
set(pgl_font_files "")
set(pgl_font_symbols "")
set(pgl_fonts_found ON)
list(LENGTH pgl_glut_fonts n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET pgl_glut_fonts ${i} symbol)
  list(GET pgl_glut_fonts ${j} file)
  unset(path CACHE)
  find_file(path NAMES ${file} PATHS ${PGL_X_FONT_DIRS} NO_DEFAULT_PATH)
  if(NOT path)
    set(pgl_fonts_found OFF)
  endif()
  list(APPEND pgl_font_args ${symbol}=${path})
  list(APPEND pgl_font_files ${path})
  list(APPEND pgl_font_symbols ${symbol})
  unset(path CACHE)
endforeach()
set(pgl_fonts_c ${CMAKE_CURRENT_BINARY_DIR}/glut_fonts.c)
if(pgl_fonts_found)
  add_custom_command(OUTPUT ${pgl_fonts_c}
    COMMAND pgl_pcf_font ${pgl_fonts_c} ${pgl_font_args}
    DEPENDS pgl_pcf_font ${pgl_font_files}
    COMMENT "GLUT bitmap fonts from the X fonts")
else()
  message(WARNING "GLUT: the X bitmap fonts (xfonts-base, xfonts-75dpi) are not installed; "
                  "GLUT's bitmap fonts are built empty")
  add_custom_command(OUTPUT ${pgl_fonts_c}
    COMMAND pgl_pcf_font ${pgl_fonts_c} --empty ${pgl_font_symbols}
    DEPENDS pgl_pcf_font)
endif()
target_sources(pgl_objects PRIVATE ${pgl_fonts_c})
