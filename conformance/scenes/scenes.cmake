# The list of image scenes. Thresholds are strict unless a comment cites the GL 1.1
# rule that lets two conforming implementations differ.
pgl_add_scene(primitives)
pgl_add_scene(shading_flat SOURCE shading.c ARGS flat)
# Smooth colours: GL 1.1 section 3.5.1 (and 3.4.1 for lines) defines the interpolated
# value, but section 2.1.1 asks floating-point arithmetic only to be accurate to "about
# 1 part in 10^5" and section 2.13.9 leaves open how the result is rounded to the
# framebuffer's fixed point: colour channels may differ by a little. Coverage may not,
# so every pixel must still be within +-2.
set(SMOOTH_COLOURS --min-identical 0 --tolerance 2 --min-within 100)
pgl_add_scene(shading_smooth SOURCE shading.c ARGS smooth COMPARE ${SMOOTH_COLOURS})
pgl_add_scene(quad_split COMPARE ${SMOOTH_COLOURS})
# The same splits once clipping cuts the shape (view volume side, user plane, near plane),
# filled and outlined (no diagonal may show): issue 13.
foreach(shape quads strip polygon)
  pgl_add_scene(quad_clip_${shape} SOURCE quad_clip.c ARGS ${shape} fill COMPARE ${SMOOTH_COLOURS})
  pgl_add_scene(quad_clip_${shape}_line SOURCE quad_clip.c ARGS ${shape} line
                COMPARE ${SMOOTH_COLOURS})
endforeach()
pgl_add_scene(points_lines)
pgl_add_scene(polygon_mode)
pgl_add_scene(culling)
pgl_add_scene(scissor_clear)
pgl_add_scene(depth_funcs)
pgl_add_scene(color_mask)
pgl_add_scene(matrix_stack SOURCE transforms.c ARGS stack)
pgl_add_scene(perspective SOURCE transforms.c ARGS perspective)
pgl_add_scene(ortho SOURCE transforms.c ARGS ortho)
pgl_add_scene(viewport_depthrange SOURCE viewport_clip.c ARGS viewport)
pgl_add_scene(clip_planes SOURCE viewport_clip.c ARGS planes)
pgl_add_scene(clip_near SOURCE viewport_clip.c ARGS near)
pgl_add_scene(rect_37x23 SOURCE rect_sizes.c ARGS 37x23)
pgl_add_scene(rect_1x1 SOURCE rect_sizes.c ARGS 1x1)
pgl_add_scene(rect_1x300 SOURCE rect_sizes.c ARGS 1x300)
pgl_add_scene(rect_300x1 SOURCE rect_sizes.c ARGS 300x1)
pgl_add_scene(rect_97x89 SOURCE rect_sizes.c ARGS 97x89)
foreach(format RGBA BGRA ARGB)
  pgl_add_scene(osmesa_${format} SOURCE osmesa_format.c ARGS ${format} 1 0)
endforeach()
pgl_add_scene(osmesa_RGBA_yup0 SOURCE osmesa_format.c ARGS RGBA 0 0)
pgl_add_scene(osmesa_RGBA_rowlength SOURCE osmesa_format.c ARGS RGBA 1 70)
# The 3-byte formats cannot be held to Mesa 22's own: its OSMesa (gallium) refuses
# OSMESA_BGR in OSMesaMakeCurrent ("unsupported format/type"), though osmesa.h lists it,
# and fills an OSMESA_RGB buffer with 4-byte pixels (the picture comes out sheared and
# repeated). The program's picture does not depend on the layout, so PGL's 3-byte
# pictures are held to Mesa's OSMESA_RGBA one with alpha written as 255.
pgl_add_scene(osmesa_RGB SOURCE osmesa_format.c ARGS RGB 1 0 REF_ARGS RGBA 1 0 opaque)
pgl_add_scene(osmesa_BGR SOURCE osmesa_format.c ARGS BGR 1 0 REF_ARGS RGBA 1 0 opaque)
pgl_add_scene(osmesa_BGR_yup0 SOURCE osmesa_format.c ARGS BGR 0 0 REF_ARGS RGBA 0 0 opaque)
pgl_add_scene(osmesa_RGB_rowlength_yup0 SOURCE osmesa_format.c ARGS RGB 0 67 REF_ARGS RGBA 0 67 opaque)
pgl_add_scene(readpixels)

# The exchange's settings must not show in the picture: the same scene with one-span
# messages, the largest messages, contiguous strips instead of interleaved rows,
# one-primitive shares, two-step routing (a 2 x 2 grid at 4 ranks; direct below), and
# MPI messages instead of shared memory, each at 1 to 4 ranks, byte for byte the same.
set(PGL_EXCHANGE_VARIANTS default PGL_MESSAGE_SPANS=1 PGL_MESSAGE_SPANS=16777216
    PGL_ROWS=strips PGL_BATCH=1,PGL_ROWS=strips,PGL_MESSAGE_SPANS=3
    PGL_EXCHANGE_BYTES=4096 PGL_ROUTING=two-step,PGL_BATCH=7,PGL_MESSAGE_SPANS=5
    PGL_TRANSPORT=messages,PGL_MESSAGE_SPANS=1
    PGL_TRANSPORT=messages,PGL_EXCHANGE_BYTES=4096,PGL_ROWS=strips)
pgl_add_scene(exchange_settings_depth SOURCE depth_funcs.c VARIANTS ${PGL_EXCHANGE_VARIANTS})
pgl_add_scene(exchange_settings_smooth SOURCE shading.c ARGS smooth COMPARE ${SMOOTH_COLOURS}
              VARIANTS ${PGL_EXCHANGE_VARIANTS})
# Replicated streams: a rank keeps only the vertices of its own batches of a primitive
# (src/record/share.h). Batches of 1 and 2 units cut every primitive between the ranks,
# within a glBegin/glEnd and across them (points, lines, triangles, quads; strips and fans
# kept whole; glMaterial per vertex; display lists; vertex arrays): byte for byte the same.
set(PGL_BATCH_VARIANTS default PGL_BATCH=1 PGL_BATCH=2)
pgl_add_scene(batches_primitives SOURCE primitives.c VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_points_lines SOURCE points_lines.c VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_material SOURCE lighting.c ARGS material_begin_end
              COMPARE ${SMOOTH_COLOURS} VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_lists SOURCE lists.c ARGS types VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_lists_open SOURCE lists.c ARGS open VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_lists_forbidden SOURCE lists.c ARGS forbidden VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_arrays SOURCE arrays.c ARGS types VARIANTS ${PGL_BATCH_VARIANTS})
# Display lists, vertex arrays, attribute stacks (flat shading: strict).
foreach(variant nested execute regen types forbidden)
  pgl_add_scene(lists_${variant} SOURCE lists.c ARGS ${variant})
endforeach()
foreach(variant types interleaved elements lists enable nocopy)
  pgl_add_scene(arrays_${variant} SOURCE arrays.c ARGS ${variant})
endforeach()
pgl_add_scene(attrib)
# Lighting (GL 1.1 section 2.13) and fog (3.9). Lit colours are computed in floating
# point from the same equations; section 2.1.1 asks only "about 1 part in 10^5" of that
# arithmetic and section 2.13.9 leaves the rounding to the framebuffer open, so channels
# may differ by a little, as for smooth shading; coverage may not (every pixel within
# +-2). Fog factors likewise (section 3.9 computes f in floating point).
foreach(v directional positional spot multi shininess local_viewer two_side one_side
          two_side_clipped cm_ambient cm_diffuse cm_specular cm_emission cm_ambient_and_diffuse cm_back
          normalize rescale flat material_begin_end)
  pgl_add_scene(light_${v} SOURCE lighting.c ARGS ${v} COMPARE ${SMOOTH_COLOURS})
endforeach()
foreach(v linear exp exp2 linear_lit)
  pgl_add_scene(fog_${v} SOURCE fog.c ARGS ${v} COMPARE ${SMOOTH_COLOURS})
endforeach()
# Lighting and fog state compiled into display lists, glMaterial inside a compiled
# glBegin/glEnd, and push/pop of the lighting and fog groups: lit and fogged colours,
# so the lighting threshold above.
foreach(v state material attrib)
  pgl_add_scene(lists_lighting_${v} SOURCE lists_lighting.c ARGS ${v} COMPARE ${SMOOTH_COLOURS})
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/textures.cmake)
# The colour operations of chapter 4 (issue 15): blending, the alpha test, the logic op,
# glDrawBuffer(GL_NONE). Flat colours, exact 8-bit arithmetic: strict. The translucent
# scene has smooth colours and textures (SMOOTH_COLOURS, as shading_smooth), and runs over
# the exchange's settings and both transports: order-dependent, yet byte for byte the
# same at 1 to 4 ranks.
foreach(v blend alpha_test logic_op draw_none)
  pgl_add_scene(color_ops_${v} SOURCE color_ops.c ARGS ${v})
endforeach()
pgl_add_scene(color_ops_translucent SOURCE color_ops.c ARGS translucent COMPARE ${SMOOTH_COLOURS}
              VARIANTS ${PGL_EXCHANGE_VARIANTS})
# Destination alpha is 1 without alpha bits: PGL's OSMESA_RGB picture against Mesa's RGBA
# one with alpha held at 1 (Mesa's own RGB buffers are unusable, as above).
pgl_add_scene(color_ops_rgb_dst_alpha SOURCE color_ops.c ARGS rgb_dst_alpha
              REF_ARGS rgba_dst_alpha_ref)
# The stencil buffer (issue 15): its idioms, stencil-order dependent and so byte-identical
# at every rank count; the count scene over every exchange setting and transport.
pgl_add_scene(stencil_mask SOURCE stencil.c ARGS mask)
pgl_add_scene(stencil_mask_textured SOURCE stencil.c ARGS mask textured)
pgl_add_scene(stencil_count SOURCE stencil.c ARGS count)
pgl_add_scene(stencil_cap SOURCE stencil.c ARGS cap)
pgl_add_scene(stencil_ops SOURCE stencil.c ARGS ops)
pgl_add_scene(stencil_clear SOURCE stencil.c ARGS clear)
pgl_add_scene(exchange_settings_stencil SOURCE stencil.c ARGS count
              VARIANTS ${PGL_EXCHANGE_VARIANTS})
# Polygon offset and the stipples (issue 15): the hidden-line idiom in each offset mode
# (lit surface: SMOOTH_COLOURS; the wireframe's pixels must all be there), dashed lines,
# strips and loops, wide and outlined (smooth colours along the lines: SMOOTH_COLOURS),
# the polygon stipple (strict coverage). Batches of 1 and 2 units cut the strips between
# ranks: the pattern must carry on as on one rank.
foreach(variant offset_fill offset_line offset_point lines lines_clipped polygon)
  pgl_add_scene(rastops_${variant} SOURCE rastops.c ARGS ${variant} COMPARE ${SMOOTH_COLOURS})
endforeach()
pgl_add_scene(batches_rastops_lines SOURCE rastops.c ARGS lines COMPARE ${SMOOTH_COLOURS}
              VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_rastops_lines_clipped SOURCE rastops.c ARGS lines_clipped
              COMPARE ${SMOOTH_COLOURS} VARIANTS ${PGL_BATCH_VARIANTS})
# GLU quadrics (issue 16): Mesa's libGLU on Mesa against PGL's GLU on PGL, every draw
# style, normal mode and orientation, textured and not. Lit surfaces and lines carry
# interpolated colours (SMOOTH_COLOURS, as the lighting scenes); textured ones the
# nearest texel's edge too (TEXTURE_COLOURS, textures.cmake). The vertices themselves are
# held call for call against Mesa's GLU by glu_quadric.test_glu_quadric_mesa.
foreach(v lit flat inside line silhouette point unlit list)
  pgl_add_scene(quadrics_${v} SOURCE quadrics.c ARGS ${v} COMPARE ${SMOOTH_COLOURS})
endforeach()
pgl_add_scene(quadrics_textured SOURCE quadrics.c ARGS textured COMPARE ${TEXTURE_COLOURS})
# Evaluators (issue 16): Bezier patches filled (auto normals, rational, a normal map,
# flat shaded), outlined and as points, textured by a map; curves of orders 2 to 8, by
# mesh, coordinate and grid point; maps in display lists and under GL_EVAL_BIT. Lit and
# smooth surfaces: SMOOTH_COLOURS.
foreach(variant patch_fill patch_normal patch_texture patch_color_material lists)
  pgl_add_scene(eval_${variant} SOURCE eval.c ARGS ${variant} COMPARE ${SMOOTH_COLOURS})
endforeach()
# Lines and points: PGL evaluates in double by de Casteljau, Mesa in float by another
# scheme; a vertex that lands within a rounding error of a pixel boundary can move a line
# pixel over (seen: 2 of 19200), so these allow 0.05 % of pixels beyond +-2.
foreach(variant patch_line curves)
  pgl_add_scene(eval_${variant} SOURCE eval.c ARGS ${variant}
                COMPARE --min-identical 0 --tolerance 2 --min-within 99.95)
endforeach()
# Evaluated strips cut between ranks at record time (replicated streams, batches of 1
# and 2 units), as glBegin/glEnd strips are.
pgl_add_scene(batches_eval_patch_fill SOURCE eval.c ARGS patch_fill COMPARE ${SMOOTH_COLOURS}
              VARIANTS ${PGL_BATCH_VARIANTS})
pgl_add_scene(batches_eval_curves SOURCE eval.c ARGS curves
              COMPARE --min-identical 0 --tolerance 2 --min-within 99.95
              VARIANTS ${PGL_BATCH_VARIANTS})
# The accumulation buffer (issue 15): motion blur within a frame and across frame ends,
# jittered antialiasing, every operation under scissor boxes with negative values; the
# blur also over every exchange setting and transport (glAccum is an event every owner
# applies at its place in the order).
foreach(v blur blur_frames jitter ops)
  pgl_add_scene(accum_${v} SOURCE accum.c ARGS ${v})
endforeach()
pgl_add_scene(exchange_settings_accum SOURCE accum.c ARGS blur VARIANTS ${PGL_EXCHANGE_VARIANTS})
# Antialiased lines (issue 15): coverage in alpha, blended and not, at every angle and
# width, strips, loops, stipple, outlines, depth. Colours interpolate along the segments
# (SMOOTH_COLOURS); the coverage is llvmpipe's approximation of GL 1.1 section 3.4.2's
# area, which PGL computes the same way (raster/smooth.c).
foreach(v lines lines_alpha lines_textured)
  pgl_add_scene(smooth_${v} SOURCE smooth.c ARGS ${v} COMPARE ${SMOOTH_COLOURS})
endforeach()
# Stippled smooth lines: the dashes' ends are points interpolated along the segment in
# float, where Mesa's draw module and PGL round a little differently, and a dash end
# moved by 1/100 pixel changes its end pixels' coverage by a few units (section 3.4.2
# asks for the area of each dash's rectangle, which neither computes exactly).
pgl_add_scene(smooth_lines_stipple SOURCE smooth.c ARGS lines_stipple
              COMPARE --min-identical 0 --tolerance 2 --min-within 99)
# Antialiased points and polygons (issue 15): the area of each pixel square the disc or
# polygon covers, in alpha. Mesa 22 draws neither with coverage (docs/differences.md), so
# the Mesa side draws the same regions aliased at 16 x 16 times the pixels and averages
# each block (smooth_area.c); within +-2 everywhere, as blending rounds coverage to 8 bits.
set(SMOOTH_AREA --min-identical 0 --tolerance 2 --min-within 100)
foreach(v points polygons)
  pgl_add_scene(smooth_${v} SOURCE smooth_area.c ARGS ${v} REF_ARGS ${v}_ref
                COMPARE ${SMOOTH_AREA})
endforeach()
# Blended smooth lines over every exchange setting and transport: the one-rank order of
# the one-pixel spans at their owners.
pgl_add_scene(exchange_settings_smooth_lines SOURCE smooth.c ARGS lines COMPARE ${SMOOTH_COLOURS}
              VARIANTS ${PGL_EXCHANGE_VARIANTS})
# The GLU tessellator (issue 16): concave, self-crossing, holed and overlapping polygons
# under several winding rules, filled, as boundary loops, as edge-flagged outlines and
# from a display list. Flat colours: the picture is the covered region, which must be the
# same whatever triangles cover it (strict).
foreach(variant fill boundary edges list)
  pgl_add_scene(tess_${variant} SOURCE tess.c ARGS ${variant})
endforeach()
# One GL_TRIANGLES primitive per polygon, cut into small batches between the ranks.
pgl_add_scene(batches_tess_edges SOURCE tess.c ARGS edges VARIANTS ${PGL_BATCH_VARIANTS})
# Bitmaps and the raster position (issue 16): text over a lit scene, every unpack
# setting, the fragment operations. Flat raster colours: strict; the lit label's colour
# is computed in floating point (section 2.13, as the lighting scenes), so it may differ
# by a little. Batches of 1 cut the glyphs between the ranks.
pgl_add_scene(bitmaps_text SOURCE bitmaps.c ARGS text COMPARE ${SMOOTH_COLOURS}
              VARIANTS default PGL_BATCH=1)
pgl_add_scene(bitmaps_unpack SOURCE bitmaps.c ARGS unpack)
pgl_add_scene(bitmaps_ops SOURCE bitmaps.c ARGS ops)
# glDrawPixels (issue 16): every format and type, zoom, transfer and maps, depth and
# stencil images, deferred changes, the fragment operations. Strict, but for the pixel
# transfer: scale, bias and the map lookups are floating-point arithmetic whose
# rounding GL 1.1 leaves open (sections 2.1.1, 3.6.3), so those channels may differ by
# a little (SMOOTH_COLOURS, as for smooth shading).
foreach(v formats zoom depth ops)
  pgl_add_scene(draw_pixels_${v} SOURCE draw_pixels.c ARGS ${v})
endforeach()
foreach(v transfer changed)
  pgl_add_scene(draw_pixels_${v} SOURCE draw_pixels.c ARGS ${v} COMPARE ${SMOOTH_COLOURS})
endforeach()
# glCopyPixels (issue 16): colour (zoom, overlap, edges, transfer, lists), depth,
# stencil. The copied triangle has smooth colours and the transfer is floating-point
# arithmetic (SMOOTH_COLOURS, as shading_smooth and draw_pixels_transfer).
pgl_add_scene(copy_pixels_color SOURCE copy_pixels.c ARGS color COMPARE ${SMOOTH_COLOURS})
pgl_add_scene(copy_pixels_depth SOURCE copy_pixels.c ARGS depth COMPARE ${SMOOTH_COLOURS})
pgl_add_scene(copy_pixels_stencil SOURCE copy_pixels.c ARGS stencil)
