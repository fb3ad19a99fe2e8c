#pragma once
// WISP_VECTOR_CLONES before a hot function compiles it for AVX-512, AVX2 and
// baseline x86-64, and picks one at run time for the CPU it runs on, so the
// portable build's loops run as wide as the CPU allows. Every version rounds
// alike (no fused multiply-add, -ffp-contract=off; sums in fixed lanes), so
// results do not depend on the choice. Inline callees get the clone's target
// only when inlined into it: mark them [[gnu::always_inline]].
//
// Not under ThreadSanitizer: the run-time choice happens while the program is
// loaded, before the sanitizer's runtime is ready for instrumented code. The
// sanitizer builds define WISP_NO_VECTOR_CLONES too, to build in a third of
// the time: the clones are one source, so the baseline checks them all.
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define WISP_NO_VECTOR_CLONES 1
#endif
#endif
#if defined(__x86_64__) && !defined(WISP_NATIVE_BUILD) && !defined(WISP_NO_VECTOR_CLONES)
#define WISP_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define WISP_VECTOR_CLONES
#endif
