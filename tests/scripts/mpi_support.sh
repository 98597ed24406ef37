# Sourced by the MPI test scripts (test_mpi_study.sh, test_mpi_run.sh) with $tpd set: skips the test
# (exit 77) in a build without MPI or where mpirun is missing, and lets Open MPI run as root and put 3
# ranks on 2 cores.
if "$tpd" --version | grep -q "without MPI"; then echo "tpd built without MPI: skipped"; exit 77; fi
if ! command -v mpirun >/dev/null; then echo "no mpirun: skipped"; exit 77; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
