# raster/: the draw list, rasterisers, framebuffer, tile scheduler, compositors, kernels.
ndrender_add_layer(raster
  SOURCES
    compositor.cpp
    coverage_profile.cpp
    depth_cue.cpp
    dot_splats.cpp
    splat_layer.cpp
    draw_list.cpp
    edge_pieces.cpp
    face_k_buffer.cpp
    face_lighting.cpp
    face_rasterizer.cpp
    face_transmittance.cpp
    facet_culling.cpp
    fragment_buffer.cpp
    fragment_compositor.cpp
    frame_rasterizer.cpp
    framebuffer.cpp
    hidden_lines.cpp
    line_rasterizer.cpp
    raster_kernels.cpp
    raster_kernels_avx2.cpp
    raster_kernels_avx512.cpp
    stroke_tone.cpp
    stroke_transmittance.cpp
    tile_scheduler.cpp
    transmittance_compositor.cpp
  PUBLIC ndrender::projection)
# AVX-512 includes FMA: no contraction, so that its face kernel rounds as the other tables do.
set_source_files_properties(raster_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
