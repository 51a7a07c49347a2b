# Desktop integration and the Debian package (make package -> build/pedis_<version>_amd64.deb).
install(FILES pedis.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications RENAME org.pedis.Pedis.desktop)
install(FILES org.pedis.Pedis.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/pedis.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME org.pedis.Pedis.svg)

set(CPACK_PACKAGE_NAME pedis)
set(CPACK_PACKAGE_VENDOR "Pedis engineering")
set(CPACK_PACKAGE_CONTACT "Pedis engineering <pedis@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Foot scanning and skin-ulcer review workstation")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # runtime dependencies from dpkg-shlibdeps
# Plugins dpkg-shlibdeps cannot see: the platform plugins, the records' SQLite driver (the
# default database) and, for a clinic's shared database, the PostgreSQL driver.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, qt6-qpa-plugins, libqt6sql6-sqlite")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xvfb, libqt6sql6-psql")
include(CPack)
