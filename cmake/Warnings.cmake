# cartwheel_target_defaults(TARGET): warnings (as errors unless CARTWHEEL_WERROR=OFF) and sanitizers.
# Third-party headers come in through imported targets, hence as system headers, so their
# warnings do not stop our build.
function(cartwheel_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual)
  if(CARTWHEEL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(CARTWHEEL_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
