//! cargo +nightly fuzz run scene_raster: the checks of `tutor::fuzz_checks::scene_raster`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tutor::fuzz_checks::scene_raster(data));
