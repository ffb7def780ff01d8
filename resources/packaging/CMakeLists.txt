# What `cmake --install` puts where, and the .deb `cpack -G DEB` makes of it:
#   bin/treeplate, bin/treeplate-cli
#   share/treeplate/examples/, share/treeplate/templates/   (ui/session/data_dirs finds them from bin/)
#   share/applications/ID.desktop, share/metainfo/ID.metainfo.xml, share/icons/hicolor/*/apps/ID.{png,svg}
#   share/man/man1/treeplate.1, treeplate-cli.1
# tests/test_install.sh and tests/test_deb.sh check both.
include(GNUInstallDirs)

set(TREEPLATE_DESKTOP_ID io.github.treeplate.Treeplate) # as ui/app_icon.h's kDesktopId
set(TREEPLATE_HOMEPAGE "https://github.com/treeplate/treeplate" CACHE STRING
    "The project's home page, for the AppStream file and the .deb")
set(TREEPLATE_RAW_URL "https://raw.githubusercontent.com/treeplate/treeplate/main" CACHE STRING
    "Where the repository's files are served, for the AppStream screenshot")
set(TREEPLATE_PACKAGE_CONTACT "Treeplate maintainers <maintainers@treeplate.invalid>" CACHE STRING
    "The .deb's Maintainer")

install(TARGETS treeplate treeplate-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${TREEPLATE_RESOURCES_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/treeplate/examples)
install(DIRECTORY ${TREEPLATE_RESOURCES_DIR}/templates/ DESTINATION ${CMAKE_INSTALL_DATADIR}/treeplate/templates)

install(FILES ${TREEPLATE_DESKTOP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${TREEPLATE_DESKTOP_ID}.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/${TREEPLATE_DESKTOP_ID}.metainfo.xml
               @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${TREEPLATE_DESKTOP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

set(ICONS ${TREEPLATE_RESOURCES_DIR}/icons)
install(FILES ${ICONS}/treeplate.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${TREEPLATE_DESKTOP_ID}.svg)
foreach(size 16 22 24 32 48 64 128 256)
  install(FILES ${ICONS}/treeplate-${size}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME ${TREEPLATE_DESKTOP_ID}.png)
endforeach()

foreach(page treeplate treeplate-cli)
  configure_file(${page}.1.in ${CMAKE_CURRENT_BINARY_DIR}/${page}.1 @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${page}.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()

# The .deb: installed under /usr; its Depends are what dpkg-shlibdeps finds the binaries linked against
# (Qt, yaml-cpp, Graphviz's libraries; Duktape is compiled in), plus the Qt platform plugins, which Qt loads
# at run time and so no linker sees.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME treeplate)
set(CPACK_PACKAGE_VENDOR "The Treeplate developers")
set(CPACK_PACKAGE_CONTACT "${TREEPLATE_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "editor and debugger for behavior trees with memory and node templates")
set(CPACK_PACKAGE_DESCRIPTION
    "Treeplate designs behavior trees with memory and node templates (ABTM-1 and ABTM-2 YAML), steps them\n"
    "tick by tick and shows every node's state and every variable. treeplate is the Qt desktop app,\n"
    "treeplate-cli validates, expands, runs, formats and draws the same files.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${TREEPLATE_HOMEPAGE}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# RelWithDebInfo binaries are 37 MB with their debug information; the package ships them stripped.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "graphviz")
include(CPack)
