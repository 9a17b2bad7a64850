/* Preloaded into the sanitizer test run (tools/test.sh): dlclose() leaves every library mapped.
 *
 * The Vulkan loader unloads the driver (lavapipe) and the validation layer in vkDestroyInstance, before
 * LeakSanitizer looks for leaks at exit. A leak inside them is then reported with "<unknown module>" frames that
 * no suppression can name, and whatever their globals pointed to looks leaked too. With the libraries left
 * mapped, LeakSanitizer scans their globals and names their frames, so tools/sanitizers/lsan.supp can say exactly
 * which library a leak is in. Nothing else changes: a process that ends unloads everything anyway. */
#include <dlfcn.h>

int dlclose(void* handle) {
    (void)handle;
    return 0;
}
