# Warnings and sanitizers for the project's own targets, as interface targets.
add_library(wearplace_options INTERFACE)
target_compile_options(wearplace_options INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor)
if(WEARPLACE_WERROR)
  target_compile_options(wearplace_options INTERFACE -Werror)
endif()
if(WEARPLACE_SANITIZE)
  target_compile_options(wearplace_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(wearplace_options INTERFACE -fsanitize=address,undefined)
endif()
if(WEARPLACE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WEARPLACE_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -S . -B build-fuzz -DWEARPLACE_FUZZ=ON")
  endif()
  target_compile_options(wearplace_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(wearplace_options INTERFACE -fsanitize=address,undefined)
endif()
