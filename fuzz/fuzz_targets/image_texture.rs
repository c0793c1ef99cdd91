//! cargo +nightly fuzz run image_texture: the checks of `tutor::fuzz_checks::image_texture`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tutor::fuzz_checks::image_texture(data));
