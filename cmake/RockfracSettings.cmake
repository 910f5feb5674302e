# Compiler settings shared by every rockfrac target (applied through rockfrac_settings).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_library(rockfrac_settings INTERFACE)
target_compile_options(rockfrac_settings INTERFACE -Wall -Wextra)
if(ROCKFRAC_WARNINGS_AS_ERRORS)
  target_compile_options(rockfrac_settings INTERFACE -Werror)
endif()
# Bit-reproducible floating point across flag sets: no contraction of a*b+c into FMA, so
# the state hash does not depend on -march (tooling.md section 5).
target_compile_options(rockfrac_settings INTERFACE -ffp-contract=off)
if(ROCKFRAC_X86_64_V3)
  target_compile_options(rockfrac_settings INTERFACE -march=x86-64-v3)
endif()
if(ROCKFRAC_SANITIZE)
  target_compile_options(rockfrac_settings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rockfrac_settings INTERFACE -fsanitize=address,undefined)
endif()
target_include_directories(rockfrac_settings INTERFACE ${PROJECT_SOURCE_DIR})
