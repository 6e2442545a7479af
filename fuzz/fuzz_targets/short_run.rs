#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| cpgwalk_fuzz::short_run(data));
