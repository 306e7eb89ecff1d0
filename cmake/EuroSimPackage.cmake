# The Debian package (scripts/package.sh, or `cpack --preset deb` after a Release build): everything
# EuroSimInstall.cmake installs, under /usr. The shared-library dependencies come from dpkg-shlibdeps; the
# plot font is a data dependency that dpkg-shlibdeps cannot see.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "eurosim")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "EuroSim")
set(CPACK_PACKAGE_CONTACT "EuroSim developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Simulator and strategy workbench for a Eurobot 2015 robot")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "EuroSim hosts a Eurobot 2015 robot's decision making, a GOAP planner whose\n"
    "action values come from a policy trained with SARSA, and shows the board, the\n"
    "robots and the plans in an SDL2 + Dear ImGui window. Every command also runs\n"
    "headless: matches, training, the thesis's experiments (also as Slurm or GNU\n"
    "parallel jobs) and a live link to the robot over ZeroMQ.")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "parallel, slurm-client")
include(CPack)
