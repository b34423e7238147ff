/* The entry points PGL does not implement yet: the STUB rows of the entry table.
 *
 * Not declared in the headers, so a program that uses one fails to build against PGL;
 * exported, so that a binary built against Mesa's libraries still loads. A call records
 * GL_INVALID_OPERATION and leaves a message naming the entry point (pglLastMessage), and
 * returns zero (GL_FALSE, 0, NULL): never a silent no-op, never a crash. Made from the
 * table, so implementing an entry point removes its stub by itself. */
#include "api/entry_types.h"
#include "context/context.h"
#include "pgl_visibility.h"

static void missing(const char *name)
{
    pgl_context *ctx = pgl_current_context();
    if (!ctx)
        return; /* as every GL call without a current context */
    ctx->entry = name;
    pgl_error_why(ctx, GL_INVALID_OPERATION, "not implemented by PGL yet: the call was ignored");
}

/* A stub's parameters are the entry point's, for its prototype, and unused. */
#pragma GCC diagnostic ignored "-Wunused-parameter"

/* What a stub returns, by the row's return type. */
#define PGL_STUB_RETURN_void
#define PGL_STUB_RETURN_GLboolean return GL_FALSE;
#define PGL_STUB_RETURN_GLenum return 0;
#define PGL_STUB_RETURN_GLint return 0;
#define PGL_STUB_RETURN_GLuint return 0;
#define PGL_STUB_RETURN_OSMesaContext return NULL;
#define PGL_STUB_RETURN_OSMESAproc return NULL;
#define PGL_STUB_RETURN_pgl_cstring return NULL;
#define PGL_STUB_RETURN_pgl_nurbs_ptr return NULL;
#define PGL_STUB_RETURN_pgl_quadric_ptr return NULL;
#define PGL_STUB_RETURN_pgl_tess_ptr return NULL;

#define PGL_STUB_IMPLEMENTED(ret, name, params)
#define PGL_STUB_STUB(ret, name, params)                                                \
    PGL_API ret name params                                                             \
    {                                                                                   \
        missing(#name);                                                                 \
        PGL_STUB_RETURN_##ret                                                           \
    }
#define PGL_LIST_OP(name, check, apply, where)
#define PGL_ENTRY(api, status, ret, name, params) PGL_STUB_##status(ret, name, params)
#include "api/entries.def"
