/* Fatal signals after PGL's own MPI_Init (see crash.h).
 *
 * The saved actions are process state with no owner to hand them to: a signal's action
 * is itself process-wide, and the save and the restore happen once, around the one
 * MPI_Init PGL makes. */
#define _POSIX_C_SOURCE 200809L /* sigaction */
#include "comm/crash.h"

#include <signal.h>
#include <string.h>

static const int fatal_signals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
#define NSIGNALS (sizeof fatal_signals / sizeof fatal_signals[0])

static struct sigaction saved[NSIGNALS];
static int have_saved;

void pgl_crash_save(void)
{
    for (size_t i = 0; i < NSIGNALS; i++)
        sigaction(fatal_signals[i], NULL, &saved[i]);
    have_saved = 1;
}

void pgl_crash_restore(void)
{
    if (!have_saved)
        return;
    for (size_t i = 0; i < NSIGNALS; i++) {
        struct sigaction now;
        sigaction(fatal_signals[i], NULL, &now);
        if (memcmp(&now.sa_handler, &saved[i].sa_handler, sizeof now.sa_handler) != 0 ||
            now.sa_flags != saved[i].sa_flags)
            sigaction(fatal_signals[i], &saved[i], NULL);
    }
}
