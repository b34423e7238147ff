/* Fatal signals after PGL's own MPI_Init (comm/mpi.c).
 *
 * Open MPI's MPI_Init installs handlers for SIGSEGV, SIGBUS, SIGFPE and SIGABRT that
 * print a backtrace: a crash inside malloc (glibc's abort on a double free, say) then
 * deadlocks in that handler's own allocations, and the process stays alive for ever with
 * the job waiting on it. When PGL starts MPI on the program's behalf, the program asked
 * for no such handlers, so PGL gives those signals back what they had before MPI_Init (the
 * default action, or a sanitizer's handler): the process ends at once, and mpirun, seeing
 * a rank die by a signal, ends the job. A program that starts MPI itself keeps MPI's
 * handlers: that is its choice. */
#ifndef PGL_COMM_CRASH_H
#define PGL_COMM_CRASH_H

/* The signals' actions now, before MPI_Init. */
void pgl_crash_save(void);
/* After MPI_Init: those actions again, for every signal MPI_Init changed. */
void pgl_crash_restore(void);

#endif
