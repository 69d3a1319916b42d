# Compiler flags shared by every target of the project: warnings always on, sanitizers on request.
add_library(planemesh_flags INTERFACE)
target_compile_options(planemesh_flags INTERFACE -Wall -Wextra -Wpedantic)
if(PLANEMESH_WERROR)
  target_compile_options(planemesh_flags INTERFACE -Werror)
endif()
# float-cast-overflow is part of clang's "undefined" but not of gcc's: named, it makes the gcc
# build stop at a double converted to an integer it does not fit, as the fuzz targets do.
if(PLANEMESH_SANITIZE)
  target_compile_options(planemesh_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow
                                                   -fno-sanitize-recover=undefined,float-cast-overflow
                                                   -fno-omit-frame-pointer)
  target_link_options(planemesh_flags INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
