//! The draw's loops compiled a second time with AVX2, taken when the CPU has it (checked once
//! and cached by the standard library). The code is the same Rust: with AVX2 the compiler only
//! encodes the same IEEE operations with three operands (fewer register copies) and may put
//! more lanes in one instruction. FMA is not enabled, so no multiply and add is fused into one
//! rounding: the images are the same bits on every CPU. `tests/avx2.rs` renders every shader
//! both ways (`$TUTOR_NO_AVX2` asks for the portable path), and `tests/threads.rs` compares the
//! one-thread draw with the tiled one, which stays portable (with AVX2 its phong frames were
//! 5% slower on two threads).

/// Calls `f`, compiled with AVX2 where the CPU has it and `$TUTOR_NO_AVX2` is not set.
#[inline(always)]
pub(crate) fn with_avx2<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: `avx2` needs nothing but a CPU with AVX2, which `has_avx2` just checked.
        return unsafe { avx2(f) };
    }
    f()
}

/// Whether the CPU has AVX2 and the environment does not ask for the portable path.
#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    use std::sync::OnceLock;
    static AVX2: OnceLock<bool> = OnceLock::new();
    *AVX2.get_or_init(|| std::is_x86_feature_detected!("avx2") && std::env::var_os("TUTOR_NO_AVX2").is_none())
}

/// `f()`, with `f` (inlined here) compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn avx2<R>(f: impl FnOnce() -> R) -> R {
    f()
}
