/* OSMesaGetProcAddress: the GL and OSMesa entry points by name, from the entry table.
 *
 * As Mesa's: GL and OSMesa names, not GLU's (GLU is a library of its own). The stubs
 * are found too, since a program that looks up a GL 1.1 name and calls it must get the
 * error, not a NULL pointer to call. The table's rows are in strcmp order, and the GLU
 * rows come last, so the GL and OSMesa rows are a sorted prefix to bisect. */
#include "api/entry_types.h"
#include "pgl_visibility.h"

#include <stdlib.h>
#include <string.h>

/* Every row's function, declared: the headers declare the implemented ones; these
 * declarations also cover the stubs (api/stubs.c). */
#define PGL_LIST_OP(name, check, apply, where)
#define PGL_ENTRY(api, status, ret, name, params) ret name params;
#include "api/entries.def"

typedef struct named_entry {
    const char *name;
    OSMESAproc entry;
} named_entry;

#define PGL_LOOKUP_OSMESA(name) {#name, (OSMESAproc)name},
#define PGL_LOOKUP_GL(name) {#name, (OSMESAproc)name},
#define PGL_LOOKUP_GLU(name)
static const named_entry entries[] = {
#define PGL_LIST_OP(name, check, apply, where)
#define PGL_ENTRY(api, status, ret, name, params) PGL_LOOKUP_##api(name)
#include "api/entries.def"
};

static int compare(const void *key, const void *element)
{
    return strcmp(key, ((const named_entry *)element)->name);
}

PGL_API OSMESAproc OSMesaGetProcAddress(const char *funcName)
{
    if (!funcName)
        return NULL;
    const named_entry *found =
        bsearch(funcName, entries, sizeof entries / sizeof entries[0], sizeof entries[0], compare);
    return found ? found->entry : NULL;
}
