# Packaging: CPack .deb, desktop entry, AppStream metainfo, icon.
include(GNUInstallDirs)
install(FILES org.waterline.Waterline.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES org.waterline.Waterline.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/waterline.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME org.waterline.Waterline.svg)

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
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
