//! The preshape service, and a loopback HTTP client for its socket tests and load benchmark.

pub mod loopback;
pub mod service;
