# Packaging: CPack .deb, desktop entry, AppStream metainfo, icon, man pages, the docs.
include(GNUInstallDirs)
install(FILES org.waterline.Waterline.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.waterline.Waterline.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/waterline.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME org.waterline.Waterline.svg)
# The docs the man pages and --help point at, and the licence statement Debian expects.
file(GLOB _docs ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${_docs} ${PROJECT_SOURCE_DIR}/README.md copyright
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/waterline)  # Debian: /usr/share/doc/PACKAGE

# Man pages from the executables' own --help (make-man.sh, help2man), rebuilt whenever an
# executable is.
find_program(HELP2MAN_PROGRAM help2man)
set(_man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
if(HELP2MAN_PROGRAM AND TARGET waterline AND TARGET waterline-cli)
  add_custom_command(
    OUTPUT ${_man_dir}/waterline-cli.1.gz ${_man_dir}/waterline.1.gz
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make-man.sh $<TARGET_FILE_DIR:waterline-cli>
            ${_man_dir} ${PROJECT_VERSION}
    DEPENDS waterline waterline-cli ${CMAKE_CURRENT_SOURCE_DIR}/make-man.sh
    COMMENT "Man pages from --help (help2man)" VERBATIM)
  add_custom_target(waterline_man ALL DEPENDS ${_man_dir}/waterline-cli.1.gz ${_man_dir}/waterline.1.gz)
  install(FILES ${_man_dir}/waterline-cli.1.gz ${_man_dir}/waterline.1.gz
          DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man pages (packaging/install-deps.sh installs it)")
endif()

if(WATERLINE_BUILD_TESTS)
  # The files a desktop and a package manager read, checked by their own validators.
  add_test(NAME packaging_files
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-packaging-files.sh
                   ${CMAKE_CURRENT_SOURCE_DIR} ${_man_dir})
  set_tests_properties(packaging_files PROPERTIES LABELS "packaging" TIMEOUT 120)
endif()

set(CPACK_PACKAGE_NAME waterline)
set(CPACK_PACKAGE_VENDOR "Waterline developers")
set(CPACK_PACKAGE_CONTACT "Waterline developers <waterline@example.invalid>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY waterline)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # runtime library dependencies from dpkg-shlibdeps
# Loaded at run time, so dpkg-shlibdeps cannot see them: Qt's platform plugins (xcb for a
# desktop, offscreen for batch screenshots) and its SVG image plugin (the icon).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
