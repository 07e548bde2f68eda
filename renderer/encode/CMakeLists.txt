# encode/: PNG, the frame writer, the image I/O module loader, video, GIF.
ndrender_add_layer(encode
  SOURCES
    adler32.cpp
    frame_report.cpp
    gif_preview.cpp
    image_io.cpp
    image_writer.cpp
    png_deflate.cpp
    png_row_filter.cpp
    png_small_encoder.cpp
    png_structure.cpp
    png_writer.cpp
    video_encoder.cpp
    video_format.cpp
    video_pixels.cpp
  PUBLIC ndrender::raster ZLIB::ZLIB
  PRIVATE ${CMAKE_DL_LIBS} PkgConfig::LIBDEFLATE)
