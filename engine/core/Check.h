// Checks for programming errors: abort with the function and the values, never for bad input.
#pragma once

#include <cstdio>
#include <cstdlib>

#define TESSERA_CHECK(cond, ...)                                                       \
    do {                                                                               \
        if (!(cond)) {                                                                 \
            std::fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
            std::fprintf(stderr, __VA_ARGS__);                                         \
            std::fputc('\n', stderr);                                                  \
            std::abort();                                                              \
        }                                                                              \
    } while (false)
