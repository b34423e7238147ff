/* GLU 1.3 section 2's queries: gluGetString and gluCheckExtension.
 *
 * GLU_VERSION is "1.3", as Mesa's GLU says. GLU_EXTENSIONS is empty: Mesa's GLU lists
 * GLU_EXT_nurbs_tessellator and GLU_EXT_object_space_tess, both NURBS features, and PGL
 * has no NURBS renderer (docs/differences.md). Any other name answers NULL.
 *
 * gluCheckExtension finds a name as a whole word of a list separated by spaces (only
 * spaces: a tab is part of a word, as in Mesa's GLU); the empty name is in no list, and
 * a NULL name or list, which crashes Mesa's GLU, is in none either. */
#include <GL/glu.h>

#include <stddef.h>
#include <string.h>

#include "pgl_visibility.h"

PGL_API const GLubyte *GLAPIENTRY gluGetString(GLenum name)
{
    switch (name) {
    case GLU_VERSION: return (const GLubyte *)"1.3";
    case GLU_EXTENSIONS: return (const GLubyte *)"";
    default: return NULL;
    }
}

PGL_API GLboolean GLAPIENTRY gluCheckExtension(const GLubyte *extName,
                                               const GLubyte *extString)
{
    if (!extName || !extString)
        return GL_FALSE;
    const char *name = (const char *)extName, *list = (const char *)extString;
    const size_t length = strlen(name);

    if (length == 0)
        return GL_FALSE;
    while (*list) {
        while (*list == ' ')
            list++;
        const char *end = strchr(list, ' ');
        const size_t word = end ? (size_t)(end - list) : strlen(list);
        if (word == length && memcmp(list, name, length) == 0)
            return GL_TRUE;
        list += word;
    }
    return GL_FALSE;
}
