# core/project: the project file (.wlproj, docs/formats.md "Project file"): the input,
# every parameter of the table, the sonar extrinsics and their history, the result
# folder, the views' state and the measurements; read with migration, written atomically.
waterline_core_module(project
  DEPS wl_pipeline wl_io wl_geometry wl_common
  LIBS nlohmann_json::nlohmann_json)
