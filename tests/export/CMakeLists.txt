# Export tests: the glTF writer and exporter, the POV-Ray writer, camera and runner, and the checks
# by the real tools (Khronos glTF-Validator and three.js under Node; POV-Ray itself).

ndrender_add_gtest(export_test
  gltf_writer_test.cpp
  gltf_exporter_test.cpp
  gltf_geometry_test.cpp
  html_exporter_test.cpp
  off_export_test.cpp
  polygon_triangulation_test.cpp)
# The tests that compare frames as masks read with OpenImageIO (image_masks.h): IMAGEIO
# (tests/CMakeLists.txt says why).
ndrender_add_gtest(export_image_test
  pov_test.cpp
  pov_crosscheck_test.cpp
  vector_crosscheck_test.cpp
  vector_tone_test.cpp
  image_masks.cpp
  IMAGEIO)
target_include_directories(export_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(export_image_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The SVG and PDF cross-check rasterises with librsvg and poppler (setup.sh --tests installs
# librsvg2-bin and poppler-utils). A missing tool is a broken setup: the test fails naming it.
ndrender_use_vector_rasterisers(export_image_test)

# Everything below is the checks by the real tools and the two programs that feed them:
# NDRENDER_GLTF_TOOL_CHECKS=OFF (CMakeLists.txt) leaves them out.
if(NOT NDRENDER_GLTF_TOOL_CHECKS)
  return()
endif()

# Node runs the glTF checks. Missing node is a broken setup (setup.sh installs it): the tests are
# still added and fail with a message, never silently skipped.
find_program(NODE node)
set(NDRENDER_NODE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/node)
set(NDRENDER_EXPORT_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${NDRENDER_EXPORT_OUT})
if(NODE)
  set(_node ${NODE})
else()
  set(_node /nonexistent/node-not-found-run-setup.sh--tests)
endif()

# The synthetic fixture: closed-form data through the writer, checked by both tools.
add_executable(gltf_fixture gltf_fixture.cpp)
target_link_libraries(gltf_fixture PRIVATE ndrender_with_imageio ndrender_warnings)
add_test(NAME ExportGltfFixtureWrite
         COMMAND gltf_fixture ${NDRENDER_EXPORT_OUT}/fixture)
set_tests_properties(ExportGltfFixtureWrite PROPERTIES FIXTURES_SETUP gltf_fixture)
add_test(NAME ExportGltfFixtureChecks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf_checks.sh ${_node} ${NDRENDER_NODE_DIR}
                 ${NDRENDER_EXPORT_OUT}/fixture.expect.json
                 ${NDRENDER_EXPORT_OUT}/fixture.glb ${NDRENDER_EXPORT_OUT}/fixture.gltf)
set_tests_properties(ExportGltfFixtureChecks PROPERTIES FIXTURES_REQUIRED gltf_fixture)

# Every scene in scenes/ (and the cross-check scenes) → .glb (paper_fig1 also → .gltf), checked by
# the validator and three.js against what gltf_expect works out from the scene.
add_executable(gltf_expect gltf_expect.cpp)
target_link_libraries(gltf_expect PRIVATE ndrender_with_imageio ndrender_warnings)
file(GLOB NDRENDER_EXPORT_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json)
list(FILTER NDRENDER_EXPORT_SCENES EXCLUDE REGEX "schema\\.json$")
# A sliced object or a stereographic camera is refused by glTF export (tests/cli/export.cmake).
set(_refused)
foreach(scene ${NDRENDER_EXPORT_SCENES})
  file(READ ${scene} _text)
  if(_text MATCHES "\"(slice|stereographic)\"")
    list(APPEND _refused ${scene})
  endif()
endforeach()
if(_refused)
  list(REMOVE_ITEM NDRENDER_EXPORT_SCENES ${_refused})
endif()
foreach(scene ${NDRENDER_EXPORT_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  set(exts glb)
  if(name STREQUAL "paper_fig1")
    list(APPEND exts gltf)
  endif()
  add_test(NAME ExportGltf.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export_gltf_check.sh $<TARGET_FILE:ndrender>
                   $<TARGET_FILE:gltf_expect> ${_node} ${NDRENDER_NODE_DIR} ${scene}
                   ${NDRENDER_EXPORT_OUT}/${name} ${exts}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(ExportGltf.${name} PROPERTIES FIXTURES_SETUP gltf_${name})
endforeach()

# Edges as triangles: a few scenes that differ where tubes and ribbons can go wrong (trails,
# 1200 edges, a 3-D scene, Gaussians, an orthographic camera, hue cueing) with --edges tubes and
# --edges ribbons (.glb); and every scene whose style draws faces or cells (a face_opacity or cell
# key in the file) with --faces --edges tubes, in .glb and .gltf, 16 keys (the 120-cell's shrunk
# cells are 100 MB at 60 keys).
foreach(name paper_fig1 cell120 gaussians_3d crosscheck_gaussian_ortho crosscheck_5cube_hue)
  set(scene ${NDRENDER_EXPORT_SCENES})
  list(FILTER scene INCLUDE REGEX "/${name}\\.json$")
  foreach(edges tubes ribbons)
    add_test(NAME ExportGltfEdges.${edges}.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export_gltf_check.sh $<TARGET_FILE:ndrender>
                     $<TARGET_FILE:gltf_expect> ${_node} ${NDRENDER_NODE_DIR} ${scene}
                     ${NDRENDER_EXPORT_OUT}/${name}_${edges} glb -- --edges ${edges}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
endforeach()
set(NDRENDER_EXPORT_FACE_SCENES)
foreach(scene ${NDRENDER_EXPORT_SCENES})
  file(READ ${scene} _text)
  if(_text MATCHES "\"(face_opacity|cell_colors|cell_shrink|cells)\"")
    list(APPEND NDRENDER_EXPORT_FACE_SCENES ${scene})
  endif()
endforeach()
foreach(scene ${NDRENDER_EXPORT_FACE_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME ExportGltfFaces.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export_gltf_check.sh $<TARGET_FILE:ndrender>
                   $<TARGET_FILE:gltf_expect> ${_node} ${NDRENDER_NODE_DIR} ${scene}
                   ${NDRENDER_EXPORT_OUT}/${name}_faces glb gltf -- --faces --edges tubes
                   --max-keys 16
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(ExportGltfFaces.${name} PROPERTIES FIXTURES_SETUP gltf_${name}_faces)
endforeach()

# Blender's own glTF importer, where Blender is installed (setup.sh does not install it: ~300 MB;
# `apt-get install blender` adds these tests): shape keys, action length, last-frame positions.
# The faced scenes' --faces --edges tubes exports are checked too (polygons, camera).
find_program(BLENDER blender)
if(BLENDER)
  foreach(name paper_fig1 gaussians_4d crosscheck_gaussian_ortho)
    if(TEST ExportGltf.${name})
      add_test(NAME ExportBlender.${name}
               COMMAND ${BLENDER} -b --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py --
                       ${NDRENDER_EXPORT_OUT}/${name}.glb ${NDRENDER_EXPORT_OUT}/${name}.expect.json)
      set_tests_properties(ExportBlender.${name} PROPERTIES FIXTURES_REQUIRED gltf_${name}
                           PASS_REGULAR_EXPRESSION "import OK")
    endif()
  endforeach()
  foreach(scene ${NDRENDER_EXPORT_FACE_SCENES})
    get_filename_component(name ${scene} NAME_WE)
    add_test(NAME ExportBlender.${name}_faces
             COMMAND ${BLENDER} -b --python ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py --
                     ${NDRENDER_EXPORT_OUT}/${name}_faces.glb
                     ${NDRENDER_EXPORT_OUT}/${name}_faces.expect.json)
    set_tests_properties(ExportBlender.${name}_faces PROPERTIES FIXTURES_REQUIRED gltf_${name}_faces
                         PASS_REGULAR_EXPRESSION "import OK")
  endforeach()
else()
  message(STATUS "Blender not found: the ExportBlender.* import checks are not added "
                 "(apt-get install blender adds them)")
endif()
