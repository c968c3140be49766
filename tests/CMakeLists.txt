# Test suite: QtTest executables run by CTest. Each area has its own folder with a
# CMakeLists.txt that calls waterline_test(); folders are picked up automatically.
#   waterline_test(<name> SOURCES ... [LIBS ...] [LABELS ...] [TIMEOUT s] [GUI])
# GUI tests need a real X server (run-tests.sh starts Xvfb); the others run with the
# offscreen platform so they need none.
function(waterline_test name)
  cmake_parse_arguments(ARG "GUI" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    WATERLINE_DATA_DIR="${WATERLINE_DATA_DIR}"
    WATERLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WATERLINE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    WATERLINE_CLI="$<TARGET_FILE:waterline-cli>")
  waterline_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # Sanitized Debug builds run several times slower (packaging/run-sanitizers.sh).
  if(WATERLINE_SANITIZE OR WATERLINE_TSAN)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")
  endif()
  set(labels ${ARG_LABELS})
  if(ARG_GUI)
    list(APPEND labels gui)
    set(env "QT_QPA_PLATFORM=xcb")
  else()
    set(env "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${labels}"
    ENVIRONMENT "${env};WATERLINE_DATA_DIR=${WATERLINE_DATA_DIR};WATERLINE_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endfunction()

file(GLOB _test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _test_dirs)
foreach(_d ${_test_dirs})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()
