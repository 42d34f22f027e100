/* SPDX-License-Identifier: MIT
 * One build of librsr loaded with dlopen, for the programs that compare two
 * in one process (rsr-bench-compare-builds, rsr-bench-compare-updates): the public
 * functions they call, looked up by name. */
#ifndef RSR_BENCH_DL_BUILD_H
#define RSR_BENCH_DL_BUILD_H

#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct build {
    void *so;
    int (*load)(const char *, int, void **);
    int (*create)(int32_t, int32_t, const uint8_t *, int, void **);
    int (*preprocess)(void *);
    void (*destroy)(void *);
    int32_t (*width)(const void *);
    int32_t (*height)(const void *);
    int (*is_blocked)(const void *, int32_t, int32_t);
    int (*update)(void *, int32_t, int32_t, int);
    int (*path_create)(void **);
    void (*path_destroy)(void *);
    int (*find_path)(const void *, int32_t, int32_t, int32_t, int32_t, void *);
    int (*find_path_with)(const void *, int32_t, int32_t, int32_t, int32_t, int, void *);
    double (*cost)(const void *);
    uint32_t (*component)(const void *, int32_t, int32_t); /* NULL before 0.2 */
} build;

/* Loads librsr from `file` into b; on failure prints why, as `program`,
 * and exits 2. */
static inline void open_build(build *b, const char *file, const char *program) {
    b->so = dlopen(file, RTLD_NOW | RTLD_LOCAL);
    if (!b->so) {
        fprintf(stderr, "%s: %s\n", program, dlerror());
        exit(2);
    }
#define SYM(field, name)                                                                           \
    do {                                                                                           \
        *(void **)&b->field = dlsym(b->so, name);                                                  \
        if (!b->field) {                                                                           \
            fprintf(stderr, "%s: %s has no %s\n", program, file, name);                            \
            exit(2);                                                                               \
        }                                                                                          \
    } while (0)
    SYM(load, "rsr_map_load");
    SYM(create, "rsr_map_create");
    SYM(preprocess, "rsr_preprocess");
    SYM(destroy, "rsr_map_destroy");
    SYM(width, "rsr_map_width");
    SYM(height, "rsr_map_height");
    SYM(is_blocked, "rsr_map_is_blocked");
    SYM(update, "rsr_update_cell");
    SYM(path_create, "rsr_path_create");
    SYM(path_destroy, "rsr_path_destroy");
    SYM(find_path, "rsr_find_path");
    SYM(find_path_with, "rsr_find_path_with");
    SYM(cost, "rsr_path_cost");
#undef SYM
    *(void **)&b->component = dlsym(b->so, "rsr_map_component");
}

#endif
