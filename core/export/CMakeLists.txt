# core/export: one output of a result folder in the format of the file's extension, with
# its frame side file (docs/cli.md "export"), shared by `waterline-cli export` and the
# GUI's File > Export submenu so both write the same bytes.
waterline_core_module(export
  DEPS wl_project wl_occupancy wl_io wl_common
  LIBS nlohmann_json::nlohmann_json)
