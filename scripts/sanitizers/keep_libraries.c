/* Preloaded by scripts/sanitize.sh for the whole suite (not the CI subset): dlclose() does
 * nothing, so every shared library stays mapped until the process exits. Mesa's GL driver
 * (swrast_dri.so, llvmpipe) is loaded and unloaded with each off-screen GL context and keeps
 * some allocations only in its own globals; once it is unloaded LeakSanitizer sees them as
 * leaks from "<unknown module>", which no suppression can name. With the library still mapped
 * those allocations stay reachable from its globals (as in a normal process, where it would be
 * unloaded only at exit), and no report is made; memory that nothing points to is still a leak,
 * and is then reported with the library's name. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
