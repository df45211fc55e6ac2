// Forced inlining for the few small functions on the contact hot path. GCC's
// size heuristics left the contact law and the history rotation as calls in
// the templated pair loop (about 8 % of a settling run in call overhead and
// lost scheduling across the call; docs/performance.md).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define GRIST_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define GRIST_ALWAYS_INLINE inline
#endif
