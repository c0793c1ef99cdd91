//! cargo +nightly fuzz run clip_draw: the checks of `tutor::fuzz_checks::clip_draw`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tutor::fuzz_checks::clip_draw(data));
