# Frame files, the manifest, the output policy, frame selection (--frames, --shard) and the temporaries of interrupted
# writers. frame_files_test reads frames back with OpenImageIO itself (IMAGEIO, tests/CMakeLists.txt
# says why) and builds PNG files by hand (CRCs, zlib streams).
ndrender_add_gtest(output_tests
  frame_selection_test.cpp
  output_faults_test.cpp
  output_policy_test.cpp
  render_manifest_test.cpp
  stale_temporaries_test.cpp
  video_faults_test.cpp)
ndrender_add_gtest(output_image_tests frame_files_test.cpp IMAGEIO)
target_link_libraries(output_image_tests PRIVATE ZLIB::ZLIB)
