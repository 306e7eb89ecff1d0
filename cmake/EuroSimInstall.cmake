# What `cmake --install build --prefix P` (and the .deb, with P = /usr) installs:
#   bin/eurosim                              (app/CMakeLists.txt)
#   share/eurosim/maps/                      every map: the real field and the experiment maps
#   share/eurosim/policies/                  the shipped policies (assets/policies)
#   share/eurosim/assets/{theme,icon}/       the board theme and the icon
#   share/applications/eurosim.desktop       the desktop entry, with the icon in share/icons/hicolor
#   share/man/man1/eurosim.1.gz              the manual page (help2man, app/CMakeLists.txt)
#   share/doc/eurosim/                       README.md and docs/
# The program finds share/eurosim relative to itself (app/DataPaths.h). Fonts are not installed: the plots
# use DejaVu Sans from Debian's fonts-dejavu-core (a dependency of the package) or fontconfig.
set(EUROSIM_DATA_DEST "${CMAKE_INSTALL_DATADIR}/eurosim")

install(DIRECTORY maps/ DESTINATION "${EUROSIM_DATA_DEST}/maps" FILES_MATCHING PATTERN "*.json")
install(DIRECTORY assets/policies/ DESTINATION "${EUROSIM_DATA_DEST}/policies" FILES_MATCHING PATTERN "*.json")
install(DIRECTORY assets/theme assets/icon DESTINATION "${EUROSIM_DATA_DEST}/assets")
install(FILES assets/README.md DESTINATION "${EUROSIM_DATA_DEST}/assets")

install(FILES assets/eurosim.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES assets/icon/eurosim.svg DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
foreach(size IN ITEMS 48 256)
  install(FILES assets/icon/eurosim-${size}.png DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps"
          RENAME eurosim.png)
endforeach()

install(FILES README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(DIRECTORY docs DESTINATION "${CMAKE_INSTALL_DOCDIR}")
