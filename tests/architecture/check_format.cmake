# The declared format is kept: clang-format-14 (Debian 12's; other versions format some
# constructs differently) --dry-run -Werror over every C++ source of the tree, with the
# root's .clang-format. Fails with clang-format's own report (file:line: what differs).
# To fix: clang-format-14 -i on the files it names.
find_program(CLANG_FORMAT NAMES clang-format-14)
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format-14 not found (packaging/install-deps.sh installs it)")
endif()
set(files "")
foreach(dir core app widgets tests bench fuzz)
  file(GLOB_RECURSE found ${SOURCE_DIR}/${dir}/*.cpp ${SOURCE_DIR}/${dir}/*.hpp ${SOURCE_DIR}/${dir}/*.h)
  list(APPEND files ${found})
endforeach()
list(LENGTH files n)
if(n EQUAL 0)
  message(FATAL_ERROR "no C++ sources found under ${SOURCE_DIR}")
endif()
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${files}
  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE report)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sources not in the declared format (.clang-format):\n${report}")
endif()
message(STATUS "${n} C++ sources in the declared format")
