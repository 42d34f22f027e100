/* SPDX-License-Identifier: MIT */
#ifndef RSR_EXPORT_H
#define RSR_EXPORT_H

/* Everything is hidden (-fvisibility=hidden) unless marked; lib/librsr.sym
 * is the second fence and tests/abi/check-exports.sh diffs the two. */
#if defined(__GNUC__)
#define RSR_EXPORT __attribute__((visibility("default")))
#else
#define RSR_EXPORT
#endif

#endif
