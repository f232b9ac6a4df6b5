/* Linked into every executable of the sanitizer build only (CMakeLists.txt): dlclose does
   nothing, so that the GL drivers Mesa loads and unloads (EGL's and OSMesa's Gallium drivers,
   LLVM) stay mapped until the process exits and LeakSanitizer can name the library each leak
   is in, which its suppressions (lsan.supp) then match by name. Without it, a driver unloaded
   before the leak report shows as an unnamed or misattributed frame that no suppression can
   tell from texbench's own. Never part of a release or debug build. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
