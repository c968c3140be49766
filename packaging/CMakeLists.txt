# Packaging: CPack .deb, desktop entry, AppStream metainfo.
set(CPACK_PACKAGE_NAME waterline)
set(CPACK_PACKAGE_CONTACT "Waterline developers")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
