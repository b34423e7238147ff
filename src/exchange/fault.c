/* Fault injection for tests only (fault.h). The state is the process's (context/
 * process.h): the test harness's, read from the environment once, never set by a
 * program. */
#include "exchange/fault.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm/comm.h"
#include "context/process.h"

typedef pgl_fault fault;

static pgl_fault_state *faults(void)
{
    return &pgl_process_get()->faults;
}

static const char *const site_names[PGL_FAULT_SITES] = {
    "settings", "segments", "segment_list", "shm_release", "shm_stage", "shm_create",
    "junk_credit", "junk_spans",
};

/* One <site>:<frame>[:<rank>] entry; 0 when it reads. */
static int parse_one(const char *text, size_t len, fault *f)
{
    char buf[64];
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, text, len);
    buf[len] = '\0';
    char *colon = strchr(buf, ':');
    if (!colon)
        return -1;
    *colon = '\0';
    int site = -1;
    for (int s = 0; s < PGL_FAULT_SITES; s++)
        if (strcmp(buf, site_names[s]) == 0)
            site = s;
    char *end;
    unsigned long long frame = strtoull(colon + 1, &end, 10);
    long rank = -1;
    if (*end == ':')
        rank = strtol(end + 1, &end, 10);
    if (site < 0 || frame == 0 || *end != '\0' || rank < -1)
        return -1;
    f->site = (pgl_fault_site)site;
    f->frame = frame;
    f->rank = (int)rank;
    return 0;
}

static void read_environment(pgl_fault_state *fs)
{
    fs->read = 1;
    const char *v = getenv("PGL_TEST_FAIL_ALLOC");
    if (!v || !*v)
        return;
    for (const char *p = v; *p && fs->count < PGL_MAX_FAULTS;) {
        size_t len = strcspn(p, ",");
        if (parse_one(p, len, &fs->faults[fs->count]) == 0)
            fs->count++;
        else if (pgl_comm_rank() == 0) /* a test that arms nothing would prove nothing */
            fprintf(stderr, "pgl: PGL_TEST_FAIL_ALLOC: cannot read \"%.*s\"\n", (int)len, p);
        p += len;
        if (*p == ',')
            p++;
    }
    fs->armed = fs->count > 0;
}

void pgl_fault_frame(uint64_t frame)
{
    pgl_fault_state *fs = faults();
    if (__builtin_expect(!fs->read, 0))
        read_environment(fs);
    fs->frame = frame;
}

int pgl_fault_hit(pgl_fault_site site)
{
    const pgl_fault_state *fs = faults();
    if (__builtin_expect(!fs->armed, 1))
        return 0;
    for (int i = 0; i < fs->count; i++) {
        const fault *f = &fs->faults[i];
        if (f->site == site && f->frame == fs->frame &&
            (f->rank < 0 || f->rank == pgl_comm_rank() || site == PGL_FAULT_SHM_CREATE))
            return 1;
    }
    return 0;
}
