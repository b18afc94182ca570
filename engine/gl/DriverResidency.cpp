// Driver residency under the sanitizers.
#include "engine/gl/DriverResidency.h"

#include <cstring>

#include <dlfcn.h>
#include <link.h>

#if defined(__SANITIZE_ADDRESS__)
#define TESSERA_LEAK_CHECKED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TESSERA_LEAK_CHECKED 1
#endif
#endif

namespace tessera::gl {

void keepDriversResident() {
#ifdef TESSERA_LEAK_CHECKED
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const char* name = info->dlpi_name;
            const std::size_t n = name ? std::strlen(name) : 0;
            if (n > 7 && std::strcmp(name + n - 7, "_dri.so") == 0) dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
#endif
}

}  // namespace tessera::gl
