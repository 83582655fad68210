# Installing and packaging (docs/operations.md, "Installing"). `cmake --install BUILD --prefix P`
# lays the programs out under P with GNUInstallDirs; `cpack -G DEB` (deploy/build-package) makes
# three Debian packages from the same rules, one per component:
#   tunnelsight-server  the server, its systemd unit, /etc/tunnelsight/server.toml, the web page
#   tunnelsight-cli     the `tunnelsight` command, the Python client, the bundled sample
#   tunnelsight-viewer  the OpenGL viewer (its shaders are inside the binary)
# Their Depends come from dpkg-shlibdeps on the installed binaries, plus what the scripts call.
include(GNUInstallDirs)
# Installing (and cpack) takes what is built: the tests run it on the built tree without a second
# walk of every target.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(TS_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/tunnelsight)

# /lib/systemd/system: where Debian 12 packages put units (the unit names /usr/bin/tunnelsight-server).
install(FILES deploy/tunnelsight-server.service DESTINATION /lib/systemd/system COMPONENT server)
# /etc whatever the prefix, so that the package's conffile is where the unit looks; a private
# install under a prefix of one's own sets -DTS_INSTALL_SYSCONFDIR=etc (then PREFIX/etc).
set(TS_INSTALL_SYSCONFDIR /etc CACHE STRING "where `cmake --install` puts tunnelsight/server.toml")
install(FILES deploy/server.toml DESTINATION ${TS_INSTALL_SYSCONFDIR}/tunnelsight COMPONENT server)
install(FILES docs/operations.md docs/metrics.md docs/web.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tunnelsight-server
        COMPONENT server OPTIONAL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/web/dist/ DESTINATION ${TS_SHARE_DIR}/web COMPONENT server OPTIONAL)

install(DIRECTORY samples/ DESTINATION ${TS_SHARE_DIR}/samples COMPONENT cli)
install(FILES docs/examples/tunnelsight_client.py DESTINATION ${TS_SHARE_DIR}/python COMPONENT cli)
install(FILES docs/cli.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tunnelsight-cli COMPONENT cli)

set(CPACK_PACKAGE_NAME tunnelsight)
set(CPACK_PACKAGE_VENDOR "tunnelsight")
set(CPACK_PACKAGE_CONTACT "tunnelsight maintainers <tunnelsight@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Tunnel fire experiments in 3D: measured data, smoke, dose and sight lines")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/packages)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL server cli viewer)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# gzip: a package in seconds on a 2-core CI machine (xz takes minutes for ~80 MB of binaries).
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(CPACK_DEBIAN_SERVER_PACKAGE_NAME tunnelsight-server)
set(CPACK_DEBIAN_SERVER_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_SERVER_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/deploy/debian/postinst ${PROJECT_SOURCE_DIR}/deploy/debian/prerm
    ${PROJECT_SOURCE_DIR}/deploy/debian/postrm ${PROJECT_SOURCE_DIR}/deploy/debian/conffiles)
set(CPACK_DEBIAN_SERVER_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_SERVER_DESCRIPTION
    "tunnelsight's server: stores experiments in SQLite, computes the fields, the dose and sight\n lines, and streams scenes to viewers, scripts and the web page; with a systemd unit.")
set(CPACK_DEBIAN_CLI_PACKAGE_NAME tunnelsight-cli)
set(CPACK_DEBIAN_CLI_DESCRIPTION
    "tunnelsight's command line: import, query, dose along a route, backups, live feeds; a sample.")
set(CPACK_DEBIAN_VIEWER_PACKAGE_NAME tunnelsight-viewer)
set(CPACK_DEBIAN_VIEWER_DESCRIPTION "tunnelsight's OpenGL viewer of a server's experiments.")
include(CPack)
