// LeakSanitizer: OpenMPI, hwloc and PETSc keep process-lifetime allocations (option tables,
// plugin handles) that they never free; they are not vtank leaks. Frames of OpenMPI plugins
// unloaded at MPI_Finalize show as "<unknown module>". Only used under ASan.
extern "C" const char *__lsan_default_suppressions() {
  return "leak:libmpi.so\nleak:libopen-pal.so\nleak:libopen-rte.so\nleak:libhwloc.so\n"
         "leak:libpetsc_real.so\nleak:libHYPRE\nleak:libucp.so\nleak:libucs.so\n"
         "leak:libpmix.so\nleak:mca_\nleak:libevent\nleak:<unknown "
         "module>\nleak:__vasprintf_internal\n";
}
