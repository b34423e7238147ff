/* glutGetProcAddress: GLUT, GL and GLU functions by name, as freeglut gives them.
 *
 * The library's own export table answers: the name is looked up in the shared object
 * that holds this function (libpgl, whichever drop-in name it was loaded by), so every
 * glut*, gl* and glu* entry point it exports is found without a second list to keep in
 * step with the headers, and nothing of another library is returned. Names outside
 * those prefixes (OSMesa*, pgl*) are not GLUT's to give: NULL. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <string.h>

#include "glut/glut_internal.h"
#include "pgl_visibility.h"

PGL_API GLUTproc glutGetProcAddress(const char *procName)
{
    if (!procName || strncmp(procName, "gl", 2) != 0 || strlen(procName) > 256)
        return NULL;
    Dl_info info;
    if (!dladdr((void *)glutGetProcAddress, &info) || !info.dli_fname)
        return NULL;
    void *self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    if (!self)
        return NULL;
    void *found = dlsym(self, procName);
    dlclose(self);
    GLUTproc proc;
    /* POSIX promises that a dlsym result converts to a function pointer. */
    memcpy(&proc, &found, sizeof proc);
    return proc;
}
