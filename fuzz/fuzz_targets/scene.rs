//! Fuzz target: `shadelab::fuzzing::scene` (see that function for what it reads and checks).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| shadelab::fuzzing::scene(data));
