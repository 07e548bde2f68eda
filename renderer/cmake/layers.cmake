# ndrender_add_layer(<stage> SOURCES <files>... [PUBLIC <deps>...] [PRIVATE <deps>...]): the
# static library ndrender_<stage> of renderer/<stage>/, with the alias ndrender::<stage> (the name
# it is exported under). Its headers are found as <ndrender/<stage>/…> from the build tree and from
# an install; dependencies a layer's headers use are PUBLIC, the others PRIVATE. Every layer is
# position-independent (the image I/O module and the Python module link them into shared
# objects) and added to NDRENDER_LAYERS, in order, for ndrender_lib and the install.
set(NDRENDER_LAYERS "" CACHE INTERNAL "The library's layers, bottom first (reset at each configure)")

# -DNDRENDER_SIMD=OFF compiles every intrinsic out (core/simd.h): the build any CPU runs.
option(NDRENDER_SIMD "Compile the SSE2 and AVX2 kernels (their portable baselines always)" ON)

function(ndrender_add_layer stage)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target ndrender_${stage})
  add_library(${target} STATIC ${L_SOURCES})
  add_library(ndrender::${stage} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${NDRENDER_INCLUDE_DIR}>
                                              $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} $<BUILD_INTERFACE:ndrender_sanitizers>
                        PRIVATE ${L_PRIVATE} $<BUILD_INTERFACE:ndrender_warnings>)
  if(NOT NDRENDER_SIMD)
    target_compile_definitions(${target} PUBLIC NDRENDER_NO_SIMD)
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${stage})
  set(NDRENDER_LAYERS ${NDRENDER_LAYERS} ${target} CACHE INTERNAL "")
endfunction()
