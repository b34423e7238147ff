/* splitmix.h: the samples' pseudo-random numbers, splitmix64 (Steele, Lea and Flood,
 * "Fast splittable pseudorandom number generators", 2014): small, fast, and the same
 * sequence on every platform and in both builds of a sample, so that a scene made from
 * a seed is the same on every rank and under Mesa.
 *
 * Header-only (static functions) for the same reason as sample_util.h; kept apart from
 * it because it needs nothing (no clock, no libpng), so simulation sources such as the
 * plume's can use it too. The caller keeps the state: one uint64_t per sequence. */
#ifndef SAMPLES_SPLITMIX_H
#define SAMPLES_SPLITMIX_H

#include <stdint.h>

/* The next 64 random bits of the sequence whose state is *state. */
static inline uint64_t sample_splitmix64(uint64_t *state)
{
    uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* Uniform in [0, 1), from the top 53 bits of the next number. */
static inline double sample_unit(uint64_t *state)
{
    return (double)(sample_splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

#endif
