# Sourced by the scripts: lets Open MPI's mpirun run as root (these machines log in as
# root) and keeps its plug-ins loaded so that leak reports from them can be attributed.
export OMPI_ALLOW_RUN_AS_ROOT=1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_mca_base_component_disable_dlclose=1
# Two cores, more ranks in the tests: never let a rank spin waiting for another.
export OMPI_MCA_mpi_yield_when_idle=1
# hwloc's GL plug-in finds GPUs by connecting to the X displays :0, :1, ...: an MPI job
# started while a test's Xvfb holds such a display keeps a connection to it, and dies
# (Xlib's exit on a broken connection) when that server goes away. PGL renders in
# software and has no GPU to find.
export HWLOC_COMPONENTS=-gl
