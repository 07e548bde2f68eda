# core/: errors, files written atomically, the JSON reader, threads, sRGB, SIMD levels.
ndrender_add_layer(core
  SOURCES
    atomic_file.cpp
    error.cpp
    external_program.cpp
    huge_pages.cpp
    image_limits.cpp
    input_errors.cpp
    input_file.cpp
    interrupt_cleanup.cpp
    join_names.cpp
    json_reader.cpp
    json_size.cpp
    nearest_name.cpp
    output_folder.cpp
    number_text.cpp
    parallel_for.cpp
    simd.cpp
    srgb.cpp
  PUBLIC Threads::Threads)
