//! libcpgwalk: the C library. Every `extern "C"` function of the `cpgwalk-c` crate
//! (bindings/c/src, declared in bindings/c/include/cpgwalk.h) is exported from the cdylib and
//! the staticlib built from this crate; nothing else is here.

pub use cpgwalk_c::*;
