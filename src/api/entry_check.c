/* A compile-time check of the entry table against the public headers: each IMPLEMENTED
 * row must name a function the header declares, with the row's prototype. A row marked
 * IMPLEMENTED that the header lacks, or a header declaration that drifted from the
 * table, stops the build here. (That the headers declare nothing else, and that the
 * library exports exactly the table, is the api.table test's part: C cannot ask whether
 * a name is declared.) */
#include "api/entry_types.h"

#define PGL_CHECK_IMPLEMENTED(ret, name, params)                                        \
    _Static_assert(__builtin_types_compatible_p(__typeof__(&name), ret(*) params),     \
                   #name " is declared with another prototype than the entry table's");
#define PGL_CHECK_STUB(ret, name, params)
#define PGL_LIST_OP(name, check, apply, where)
#define PGL_ENTRY(api, status, ret, name, params) PGL_CHECK_##status(ret, name, params)
#include "api/entries.def"
