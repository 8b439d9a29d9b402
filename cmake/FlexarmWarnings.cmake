# Warnings and sanitizers for flexarm's own targets only; never propagated to consumers.
function(flexarm_project_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
    if(FLEXARM_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
  if(FLEXARM_SANITIZE)
    set(sanitizers ${FLEXARM_SANITIZE})
    # GCC's "undefined" leaves out float-cast-overflow (Clang's includes it), and out-of-range
    # float-to-int casts (piece and sample counts on extreme inputs) are undefined behaviour too
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND sanitizers MATCHES "undefined" AND NOT sanitizers MATCHES "float-cast-overflow")
      string(APPEND sanitizers ",float-cast-overflow")
    endif()
    target_compile_options(${target} PRIVATE -fsanitize=${sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${sanitizers})
  endif()
endfunction()
