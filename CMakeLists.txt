# tpd: thermal particle dynamics. Every dependency is a Debian package found by its CMake config.
cmake_minimum_required(VERSION 3.25)
project(tpd VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TPD_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TPD_NATIVE "Tune for the build machine (-march=native)" ON)

add_compile_options(-Wall -Wextra)
# sqrt of a negative number never happens in the kernels (overlaps and squares are checked first); without
# errno, sqrt is one instruction instead of a test and a library call in the contact loop.
add_compile_options(-fno-math-errno)
if(TPD_NATIVE)
  add_compile_options(-march=native)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(TPD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvodes nvecserial sunlinsolklu sunmatrixsparse sunmatrixdense sunlinsolspgmr)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(OpenMP REQUIRED)  # the force computation's threads (mechanics/contact_forces.cpp)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(tomlplusplus REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(GTest REQUIRED CONFIG)
find_package(benchmark REQUIRED CONFIG)
# MPI and hypre (Debian's libopenmpi-dev and libhypre-dev): the hypre linear solver of the heat side and
# the paths that run on several ranks. On by default when both are found; the serial build stays.
find_package(MPI COMPONENTS CXX QUIET)
find_library(HYPRE_LIBRARY HYPRE)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
# Parallel HDF5 (libhdf5-openmpi-dev, found by its pkg-config file): the frames a run on several ranks
# writes collectively.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(HDF5_MPI QUIET IMPORTED_TARGET hdf5-openmpi)
endif()
set(TPD_MPI_DEFAULT OFF)
if(MPI_CXX_FOUND AND HYPRE_LIBRARY AND HYPRE_INCLUDE_DIR AND HDF5_MPI_FOUND)
  set(TPD_MPI_DEFAULT ON)
endif()
option(TPD_MPI "Build the MPI and hypre paths" ${TPD_MPI_DEFAULT})
if(TPD_MPI AND NOT (MPI_CXX_FOUND AND HYPRE_LIBRARY AND HYPRE_INCLUDE_DIR AND HDF5_MPI_FOUND))
  message(FATAL_ERROR "TPD_MPI=ON needs MPI, hypre and parallel HDF5: "
                      "apt-get install libopenmpi-dev libhypre-dev libhdf5-openmpi-dev pkg-config")
endif()
message(STATUS "tpd: MPI and hypre ${TPD_MPI}")
if(TPD_MPI)
  find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS nvecparallel)
endif()
# HDF5's C API (io/h5.hpp): with TPD_MPI Debian's parallel library, else the serial one. The two cannot
# share a process, and the parallel one has no C++ API, so tpd uses the C API in both builds.
add_library(tpd_hdf5 INTERFACE)
if(TPD_MPI)
  target_link_libraries(tpd_hdf5 INTERFACE PkgConfig::HDF5_MPI)
else()
  find_package(HDF5 REQUIRED COMPONENTS C)  # hdf5::hdf5, the serial library
  target_link_libraries(tpd_hdf5 INTERFACE hdf5::hdf5)
endif()

add_subdirectory(numerics)
add_subdirectory(mechanics)
add_subdirectory(thermal)
add_subdirectory(analysis)
add_subdirectory(coupling)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)

# cmake --install BUILD [--prefix P]: the tpd command, the cases, the scripts it and the users call, and the
# docs. `tpd study` finds its plotting script beside the binary (P/share/tpd/scripts), or in this source tree.
include(GNUInstallDirs)
install(TARGETS tpd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tpd/cases)
install(FILES scripts/plot_study.py scripts/plot_common.py scripts/plot_2d_study.py scripts/plot_3d_study.py
              scripts/paraview_snapshot.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tpd/scripts)
install(PROGRAMS scripts/paraview_snapshot.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/tpd/scripts)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# cpack -G DEB (in BUILD): a Debian package that installs under /usr, its library dependencies found by
# dpkg-shlibdeps from the binary.
set(CPACK_PACKAGE_NAME tpd)
set(CPACK_PACKAGE_VENDOR "tpd")
set(CPACK_PACKAGE_CONTACT "tpd maintainers <tpd@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "thermal particle dynamics: DEM of heated, expanding grains with implicit heat conduction")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, python3-h5py, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview, python3-paraview, xvfb")
include(CPack)
