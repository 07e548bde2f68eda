# render/: one frame (FrameRenderer), the animation, the video.
ndrender_add_layer(render
  SOURCES
    frame_renderer.cpp
    frame_sequencer.cpp
    render_animation.cpp
    render_video.cpp
  PUBLIC ndrender::output ndrender::raster
  PRIVATE ndrender::overlay ndrender::vector)
