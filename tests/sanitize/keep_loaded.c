/* tests/sanitize/keep_loaded.c — linked into every executable of the sanitizer build only
 * (LOCKSTEP_SANITIZE=ON): dlclose keeps the library mapped (it returns success and does nothing).
 *
 * Why: the Vulkan loader dlcloses the ICD (lavapipe) and the layers at vkDestroyInstance. A leak
 * inside a library that was unloaded before LeakSanitizer runs at exit has only "<unknown module>"
 * frames, so it cannot be suppressed by library name and could not be told apart from anything
 * else. With the libraries kept, every driver frame names its library (libvulkan_lvp.so, ...) and
 * tests/sanitize/lsan.supp can suppress them by name. Nothing in Lockstep calls dlclose on a
 * library it still uses; the process exits soon after, so nothing else changes. */
int dlclose(void* handle) {
    (void)handle;
    return 0;
}
