# output/: frame files, the manifest, still files, frame selection, progress.
ndrender_add_layer(output
  SOURCES
    frame_files.cpp
    frame_selection.cpp
    output_policy.cpp
    progress.cpp
    render_manifest.cpp
    stale_temporaries.cpp
    still_file.cpp
  PUBLIC ndrender::encode
  PRIVATE ndrender::vector)

# The version that render manifests record (render_manifest.h).
set_source_files_properties(render_manifest.cpp PROPERTIES
                            COMPILE_DEFINITIONS NDRENDER_VERSION="${PROJECT_VERSION}")
