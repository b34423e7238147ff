# The texturing scenes (GL 1.1 section 3.8; issue 14). Not yet included: the PGL side
# needs the texture entry points in include/GL/gl.h. Switched on by one line at the end
# of scenes.cmake:   include(${CMAKE_CURRENT_LIST_DIR}/textures.cmake)
#
# Thresholds. Section 3.8.1 leaves the filtering arithmetic to the implementation (the
# weights of GL_LINEAR are "the" bilinear ones, computed in floating point, section
# 2.1.1 asking only about 1 part in 10^5) and says which texel is nearest only up to
# that arithmetic: a texel edge may fall one pixel over. So 99% of pixels within +-2,
# the issue's bound, for every texture scene without mipmaps.
set(TEXTURE_COLOURS --min-identical 0 --tolerance 2 --min-within 99)
# Mipmaps: section 3.8.1 lets rho "be approximated" (any function of the derivatives
# between the max of their lengths and their sum) and does not say where it is
# evaluated; Mesa's llvmpipe computes one lambda per 2 x 2 pixels. On the receding
# floors a level boundary may therefore move by a pixel or two. Measured between two
# conforming implementations, Mesa 22's llvmpipe and softpipe, on these scenes:
#   *_MIPMAP_NEAREST: 97.1-97.4% of pixels within +-2; a level-of-detail bias of only
#     0.25 (GL_TEXTURE_LOD_BIAS) gives 93.6%, of 0.5 83.6%: hence 95% within +-2;
#   *_MIPMAP_LINEAR: the blend weight between two levels follows lambda's fraction, so
#     the approximation shows as a small colour error over the whole floor: 95.5-95.7%
#     within +-16 (largest difference 43); a bias of 0.25 gives 68%: hence 93% within
#     +-16.
set(TEXTURE_LOD_LEVEL --min-identical 0 --tolerance 2 --min-within 95)
set(TEXTURE_LOD_BLEND --min-identical 0 --tolerance 16 --min-within 93)

foreach(v nearest linear min_linear)
  pgl_add_scene(texture_filter_${v} SOURCE texture_filter.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
# Minified GL_NEAREST without mipmaps aliases at the far end (64 texels in a few pixels):
# which texel is nearest hinges on the last bits of the interpolated coordinate. 99.2%
# within +-2 between llvmpipe and softpipe; 98% asked.
pgl_add_scene(texture_filter_min_nearest SOURCE texture_filter.c ARGS min_nearest
              COMPARE --min-identical 0 --tolerance 2 --min-within 98)
foreach(v nearest_mipmap_nearest linear_mipmap_nearest)
  pgl_add_scene(texture_filter_${v} SOURCE texture_filter.c ARGS ${v} COMPARE ${TEXTURE_LOD_LEVEL})
endforeach()
foreach(v nearest_mipmap_linear linear_mipmap_linear)
  pgl_add_scene(texture_filter_${v} SOURCE texture_filter.c ARGS ${v} COMPARE ${TEXTURE_LOD_BLEND})
endforeach()

# Wrap modes. Mesa 22 drops texture borders (gallium has none), so the bordered texture's
# reference is drawn without one, from the same texels (see texture_wrap.c).
foreach(v repeat clamp repeat_clamp border_colour)
  pgl_add_scene(texture_wrap_${v} SOURCE texture_wrap.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
pgl_add_scene(texture_wrap_border SOURCE texture_wrap.c ARGS border REF_ARGS border_emulated
              COMPARE ${TEXTURE_COLOURS})

# Each environment mode with each base format (DECAL is defined for RGB and RGBA only,
# table 3.18), then internal formats of fewer bits and the component counts 1-4. GL_NEAREST,
# so only the environment's arithmetic (3.8.5, in floating point: 2.1.1) and the
# rounding to the framebuffer (2.13.9) may differ.
foreach(mode modulate blend replace)
  foreach(format alpha luminance luminance_alpha intensity rgb rgba)
    pgl_add_scene(texture_env_${mode}_${format} SOURCE texture_env.c ARGS ${mode} ${format}
                  COMPARE ${TEXTURE_COLOURS})
  endforeach()
endforeach()
foreach(format rgb rgba)
  pgl_add_scene(texture_env_decal_${format} SOURCE texture_env.c ARGS decal ${format}
                COMPARE ${TEXTURE_COLOURS})
endforeach()
# Sized formats: GL 1.1 lets the implementation keep other sizes than asked (3.8.1);
# these hold PGL to the sizes Mesa 22 keeps (RGB5 5/5/5, RGBA4 4/4/4/4, R3_G3_B2
# 3/3/2, LUMINANCE4 8), which is what a program moved from Mesa sees.
foreach(format rgb5 rgba4 r3_g3_b2 luminance4 rgb5_a1 alpha4 luminance4_alpha4 intensity4
               rgba2 rgb4 1 2 3 4)
  pgl_add_scene(texture_env_modulate_${format} SOURCE texture_env.c ARGS modulate ${format}
                COMPARE ${TEXTURE_COLOURS})
  pgl_add_scene(texture_env_replace_${format} SOURCE texture_env.c ARGS replace ${format}
                COMPARE ${TEXTURE_COLOURS})
endforeach()

foreach(v object_linear eye_linear sphere_map)
  pgl_add_scene(texture_texgen_${v} SOURCE texture_texgen.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
# Lighting, fog and the colour map add floating-point colour arithmetic (2.13, 3.9) to
# the filter's: the same bound.
foreach(v lit colormap fog)
  pgl_add_scene(texture_${v} SOURCE texture_uses.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
# Mesa 22 loses the texture matrix restored by glPopMatrix for the next primitive; its
# side is given a no-op glTranslatef after each pop (texture_uses.c).
pgl_add_scene(texture_matrix SOURCE texture_uses.c ARGS matrix REF_ARGS matrix_mesa
              COMPARE ${TEXTURE_COLOURS})

foreach(v objects lists attrib)
  pgl_add_scene(texture_state_${v} SOURCE texture_state.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
# Image changes, and texture changes between two draws of one frame: PGL draws at the
# frame's end, so these hold it to GL's immediate meaning (issue 14, "Deferred
# rendering must not change meaning").
foreach(v subimage copyimage copysubimage deferred_subimage deferred_teximage
          deferred_copyteximage deferred_delete deferred_filter deferred_env)
  pgl_add_scene(texture_${v} SOURCE texture_update.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
# Every format and type glTexImage takes, the unpack settings, the 1D image calls
# (conversion of each type to the internal format's bits: table 2.6, 3.6.4).
foreach(v types unpack oned)
  pgl_add_scene(texture_unpack_${v} SOURCE texture_unpack.c ARGS ${v} COMPARE ${TEXTURE_COLOURS})
endforeach()
pgl_add_scene(texture_points_lines SOURCE texture_prims.c ARGS points_lines COMPARE ${TEXTURE_COLOURS})
# GLU's mipmaps, minified with GL_LINEAR_MIPMAP_LINEAR: the level-of-detail bound.
pgl_add_scene(texture_build_mipmaps SOURCE texture_prims.c ARGS build_mipmaps
              COMPARE ${TEXTURE_LOD_BLEND})
# Texturing happens at the rasterizing rank, before the exchange (src/texture/texture.h):
# the exchange's settings must not show in a textured picture either.
pgl_add_scene(texture_exchange_settings SOURCE texture_filter.c ARGS linear_mipmap_linear
              COMPARE ${TEXTURE_LOD_BLEND} VARIANTS ${PGL_EXCHANGE_VARIANTS})
pgl_add_scene(texture_batches_deferred SOURCE texture_update.c ARGS deferred_subimage
              COMPARE ${TEXTURE_COLOURS} VARIANTS ${PGL_BATCH_VARIANTS})
