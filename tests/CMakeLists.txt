add_subdirectory(unit)

# scripts/paraview_snapshot.sh on a small run, when Debian's ParaView (pvbatch) is installed; skipped
# (exit 77) otherwise.
add_test(NAME paraview_snapshot
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/test_paraview_snapshot.sh $<TARGET_FILE:tpd> ${PROJECT_SOURCE_DIR})
set_tests_properties(paraview_snapshot PROPERTIES SKIP_RETURN_CODE 77 LABELS "paraview")

# cmake --install into a temporary prefix; the installed tpd runs an installed case outside the source tree.
add_test(NAME install COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install PROPERTIES LABELS "install")

# tpd study spread over 2 and 3 MPI ranks gives the serial study's tables; skipped (77) without MPI.
add_test(NAME mpi_study COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/test_mpi_study.sh $<TARGET_FILE:tpd> ${PROJECT_SOURCE_DIR})
set_tests_properties(mpi_study PROPERTIES SKIP_RETURN_CODE 77 LABELS "mpi")

# tpd run on 2 and 3 MPI ranks gives the serial run's frames; a stop on one rank stops all; resume on
# another count of ranks; skipped (77) without MPI.
add_test(NAME mpi_run COMMAND bash ${PROJECT_SOURCE_DIR}/tests/scripts/test_mpi_run.sh $<TARGET_FILE:tpd> ${PROJECT_SOURCE_DIR})
set_tests_properties(mpi_run PROPERTIES SKIP_RETURN_CODE 77 LABELS "mpi" TIMEOUT 1500)
