//! cargo +nightly fuzz run obj_render: the checks of `tutor::fuzz_checks::obj_render`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tutor::fuzz_checks::obj_render(data));
