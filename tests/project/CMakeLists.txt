# The project file (core/project, docs/formats.md "Project file"): the schema's round trip,
# relative paths, migration of version 0 and the refusals (core); `waterline-cli project`,
# reconstruct and export of a project, their exit codes (CLI).
waterline_test(test_project_file SOURCES test_project_file.cpp
  LIBS wl_project wl_sim LABELS core project)
waterline_test(test_cli_project SOURCES test_cli_project.cpp
  LIBS wl_project wl_sim Qt6::Core LABELS cli project TIMEOUT 600)
add_dependencies(test_cli_project waterline-cli)
