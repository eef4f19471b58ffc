# `cpack -G DEB --config build/CPackConfig.cmake`: exorehab_<version>_<arch>.deb, its
# Depends computed by dpkg-shlibdeps from the installed executables (dpkg-dev).
set(CPACK_PACKAGE_NAME exorehab)
set(CPACK_PACKAGE_VENDOR "ExoRehab")
# A clinic's own build names its packager: -DEXOREHAB_PACKAGE_MAINTAINER="Name <mail>".
set(EXOREHAB_PACKAGE_MAINTAINER
  "ExoRehab project <maintainers@exorehab.invalid>"
  CACHE STRING "The Maintainer field of the .deb")
set(CPACK_PACKAGE_CONTACT "${EXOREHAB_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Passive-motion rehabilitation sessions on a 2-DOF upper-limb exoskeleton")
set(CPACK_PACKAGE_DESCRIPTION
  "ExoRehab drives a shoulder and elbow exoskeleton through passive sinusoidal exercises at 1 kHz\n\
(NN-ITSM adaptive controller, with the seed-001 controllers for comparison), on the simulator\n\
or two EPOS2 drives over SocketCAN, and keeps every session in SQLite. It provides exorehab,\n\
the therapist's Qt application, and exorehab-cli, the command line (sessions, replay,\n\
database, PDF reports).")
set(CPACK_PACKAGE_INSTALL_DIRECTORY exorehab)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt's own words (file dialog, standard buttons) in the interface's language.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS qt6-translations-l10n)
include(CPack)
