# Warnings and sanitizers for flexarm's own targets only; never propagated to consumers.
function(flexarm_project_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # -Wconversion: silent narrowing (double -> int counts, size_t -> int indices) is how the
    # float-cast overflows of issue 6 crept in. -Wsign-conversion (not in GCC's -Wconversion for
    # C++) is left out: Eigen's signed Index against std::size_t would bury the real findings.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wconversion)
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
    if(FLEXARM_SANITIZE_EXCLUDE)
      # after -fsanitize=: the later flag wins for the checks it names
      target_compile_options(${target} PRIVATE -fno-sanitize=${FLEXARM_SANITIZE_EXCLUDE})
    endif()
    target_link_options(${target} PRIVATE -fsanitize=${sanitizers})
  endif()
endfunction()
