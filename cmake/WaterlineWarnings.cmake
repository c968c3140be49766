# One warnings helper applied to every Waterline target (docs/architecture.md habit 13).
function(waterline_target_defaults target)
  # -Wshadow=local and -Wno-class-memaccess are GCC's; clang (the fuzz preset) has neither.
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wnon-virtual-dtor
    -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
    # Eigen, PCL and VTK headers are included as system headers; these stay quiet.
    -Wno-deprecated-copy $<$<CXX_COMPILER_ID:GNU>:-Wno-class-memaccess>)
  if(WATERLINE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(WATERLINE_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()
