# Project-wide compile settings live on INTERFACE targets, never in global flags.

add_library(ndrender_warnings INTERFACE)
target_compile_options(ndrender_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wno-sign-compare)

add_library(ndrender_sanitizers INTERFACE)
if(NDRENDER_SANITIZE)
  target_compile_options(ndrender_sanitizers INTERFACE -fsanitize=address,undefined
                                                       -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(ndrender_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
